simulation:
  end_time: 1.0
  macro_step: 0.0005
  output_interval: 0.005
