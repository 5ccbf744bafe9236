spans:
  - length: -32
