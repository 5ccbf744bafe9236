bridge:
  spans:
    - length: 30
    - length: -32
