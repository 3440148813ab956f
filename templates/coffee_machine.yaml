# Task and plan templates for coffee machine; shared ones are in _common.yaml.
schema_version: 1
category: coffee_machine
words:
  brew:
  - brew
  - make
  - prepare
templates:
- id: coffee_machine.full_cycle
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
  - '{brew} a drink into the {object}{with_settings} and take it away when it is ready.'
- id: coffee_machine.load_and_set
  skeleton:
  - load
  - settings
  settings:
  - 1
  - 2
  weight: 1.5
  task:
  - Put the {object} on the {location} and {brew} coffee{with_settings}.
- id: coffee_machine.nudge_up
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
- id: coffee_machine.nudge_down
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
