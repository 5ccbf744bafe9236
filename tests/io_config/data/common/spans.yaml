spans:
  - length: 30
  - length: 32
    elements: 8
  - length: 30
