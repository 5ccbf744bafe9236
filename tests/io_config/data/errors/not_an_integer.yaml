bridge:
  spans:
    - {length: 30, elements: 3.5}
