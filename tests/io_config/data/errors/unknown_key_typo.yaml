simulation:
  end_time: 1
bridge:
  spans:
    - lenght: 30
