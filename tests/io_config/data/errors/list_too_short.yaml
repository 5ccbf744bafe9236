bridge:
  spans: []
