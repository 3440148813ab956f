# Task and plan templates for waffle maker; shared ones are in _common.yaml.
schema_version: 1
category: waffle_maker
words:
  bake:
  - bake
  - make
  - cook
templates:
- id: waffle_maker.full_cycle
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
  - '{bake} waffles from the {object}{with_settings} and take them out when ready.'
- id: waffle_maker.load_and_set
  skeleton:
  - load
  - settings
  settings:
  - 1
  - 2
  weight: 1.5
  task:
  - Pour the {object} onto the {location} and {bake} it{with_settings}.
- id: waffle_maker.nudge_up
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
- id: waffle_maker.nudge_down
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
