# Task and plan templates for clothes dryer; shared ones are in _common.yaml.
schema_version: 1
category: clothes_dryer
words:
  dry:
  - dry
  - tumble-dry
templates:
- id: clothes_dryer.full_cycle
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
  - '{dry} the {object}{with_settings} and take it out afterwards.'
- id: clothes_dryer.load_and_set
  skeleton:
  - load
  - settings
  settings:
  - 1
  - 2
  weight: 1.5
  task:
  - Load the {object} into the {location} and {dry} it{with_settings}.
- id: clothes_dryer.nudge_up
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
- id: clothes_dryer.nudge_down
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
