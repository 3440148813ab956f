# Task and plan templates for induction cooktop; shared ones are in _common.yaml.
schema_version: 1
category: induction_cooktop
words:
  heat:
  - heat
  - cook
  - warm
templates:
- id: induction_cooktop.full_cycle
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
  - '{heat} the {object} on the {location}{with_settings} for {duration}.'
- id: induction_cooktop.load_and_set
  skeleton:
  - load
  - settings
  settings:
  - 1
  - 2
  weight: 1.5
  task:
  - Put the {object} on the {location} and {heat} it{with_settings}.
- id: induction_cooktop.nudge_up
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
- id: induction_cooktop.nudge_down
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
