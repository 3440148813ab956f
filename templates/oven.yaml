# Task and plan templates for oven; shared ones are in _common.yaml.
schema_version: 1
category: oven
words:
  bake:
  - bake
  - roast
  - cook
templates:
- id: oven.full_cycle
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
  - Bake the {object} for {duration}{with_settings}, then take it out.
- id: oven.load_and_set
  skeleton:
  - load
  - settings
  settings:
  - 1
  - 2
  weight: 1.5
  task:
  - 'Preheat-free bake: put the {object} on the {location} and cook for {duration}{with_settings}.'
- id: oven.nudge_up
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
- id: oven.nudge_down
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
