# Task and plan templates for ice maker; shared ones are in _common.yaml.
schema_version: 1
category: ice_maker
words:
  make:
  - make
  - produce
templates:
- id: ice_maker.full_cycle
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
  - Fill up with the {object}, {make} ice{with_settings} and wait until the cycle ends.
- id: ice_maker.load_and_set
  skeleton:
  - load
  - settings
  settings:
  - 1
  - 2
  weight: 1.5
  task:
  - Put the {object} in the {location} and {make} a batch of ice{with_settings}.
- id: ice_maker.nudge_up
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
- id: ice_maker.nudge_down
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
