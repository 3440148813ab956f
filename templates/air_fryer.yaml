# Task and plan templates for air fryer; shared ones are in _common.yaml.
schema_version: 1
category: air_fryer
words:
  fry:
  - air-fry
  - crisp up
  - cook
templates:
- id: air_fryer.full_cycle
  skeleton:
  - load
  - settings
  - duration
  - start
  - wait
  - unload
  settings:
  - 0
  - 2
  weight: 6
  task:
  - '{fry} the {object} for {duration}{with_settings} and take it out afterwards.'
- id: air_fryer.load_and_set
  skeleton:
  - load
  - settings
  settings:
  - 1
  - 2
  weight: 1.5
  task:
  - Put the {object} in the {location} and {fry} it for {duration}{with_settings}.
- id: air_fryer.nudge_up
  skeleton:
  - adjust
  adjust:
    direction: up
    steps:
    - 1
    - 2
  weight: 0.5
  task:
  - Turn the {part} up by {steps} position(s), to {value}.
  - Increase the {part} setting to {value}.
- id: air_fryer.nudge_down
  skeleton:
  - adjust
  adjust:
    direction: down
    steps:
    - 1
    - 2
  weight: 0.5
  task:
  - Turn the {part} down by {steps} position(s), to {value}.
  - Lower the {part} setting to {value}.
