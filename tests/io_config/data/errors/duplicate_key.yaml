bridge:
  spans:
    - length: 30
  spans: []
