bridge:
  spans:
    - length: 30
   name: x
