# Task and plan templates for refrigerator; shared ones are in _common.yaml.
schema_version: 1
category: refrigerator
words:
  store:
  - store
  - keep
  - chill
templates:
- id: refrigerator.full_cycle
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
  - '{store} the {object} in the {location}{with_settings}.'
- id: refrigerator.load_and_set
  skeleton:
  - load
  - settings
  settings:
  - 1
  - 2
  weight: 1.5
  task:
  - Put the {object} in the {location} and set {settings}.
- id: refrigerator.nudge_up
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
- id: refrigerator.nudge_down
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
