schema_version: 1
category: microwave
words:
  heat: [heat, warm up, reheat, cook]
templates:
  - id: microwave.heat_food
    skeleton: [load, settings, duration, start, wait, unload]
    settings: [1, 1]
    weight: 4
    task:
      - "{heat} the {object} for {duration}{with_settings} and take it out afterwards."
      - "I want to {heat} the {object}: put it on the {location}, cook for {duration}{with_settings}, then put it back on the {source}."
  - id: microwave.heat_and_leave
    skeleton: [load, settings, duration, start, wait]
    settings: [0, 1]
    weight: 2
    task:
      - "{heat} the {object} in the microwave for {duration}{with_settings}."
      - "Put the {object} in and microwave it for {duration}{with_settings}."
  - id: microwave.quick_start
    skeleton: [duration, start]
    weight: 1
    task:
      - "Start the microwave for {duration}."
      - "Microwave for {duration}."
  - id: microwave.power
    skeleton: [set_part]
    weight: 1
    task:
      - "Change the power level: set the {part} to {value}."
      - "Select {value} on the {part}."
