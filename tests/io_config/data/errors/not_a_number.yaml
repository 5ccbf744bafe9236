bridge:
  spans:
    - length: abc
