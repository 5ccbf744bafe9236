simulation:
  end_time: 1
