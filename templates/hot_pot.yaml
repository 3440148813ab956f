# Task and plan templates for hot pot; shared ones are in _common.yaml.
schema_version: 1
category: hot_pot
words:
  simmer:
  - simmer
  - cook
  - heat
templates:
- id: hot_pot.full_cycle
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
  - '{simmer} the {object}{with_settings} until it is done, then take it out.'
- id: hot_pot.load_and_set
  skeleton:
  - load
  - settings
  settings:
  - 1
  - 2
  weight: 1.5
  task:
  - Put the {object} in the {location} and {simmer} it{with_settings}.
- id: hot_pot.nudge_up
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
- id: hot_pot.nudge_down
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
