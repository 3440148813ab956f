# Task and plan templates for dishwasher; shared ones are in _common.yaml.
schema_version: 1
category: dishwasher
words:
  wash:
  - wash
  - clean
templates:
- id: dishwasher.full_cycle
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
  - '{wash} the {object}{with_settings} and unload it after the programme.'
- id: dishwasher.load_and_set
  skeleton:
  - load
  - settings
  settings:
  - 1
  - 2
  weight: 1.5
  task:
  - Load the {object} into the {location} and {wash} it{with_settings}.
- id: dishwasher.nudge_up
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
- id: dishwasher.nudge_down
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
