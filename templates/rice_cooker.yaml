# Task and plan templates for rice cooker; shared ones are in _common.yaml.
schema_version: 1
category: rice_cooker
words:
  cook:
  - cook
  - steam
  - prepare
templates:
- id: rice_cooker.full_cycle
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
  - '{cook} the {object}{with_settings} and take it out when it is ready.'
- id: rice_cooker.load_and_set
  skeleton:
  - load
  - settings
  settings:
  - 1
  - 2
  weight: 1.5
  task:
  - Put the {object} into the {location} and {cook} it{with_settings}.
- id: rice_cooker.nudge_up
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
- id: rice_cooker.nudge_down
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
