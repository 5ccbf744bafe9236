bridge:
  spans:
    length: 30
