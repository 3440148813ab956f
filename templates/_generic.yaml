# Generic task and plan templates: used, with _common.yaml, for a schema_version 2 HAG whose category has
# no template file of its own (a real panel outside the library's 22). They name nothing category-specific:
# every placeholder is filled from the appliance's HAG (its parts and their state labels, its objects and
# locations, its program and the variables that time it), so they fit any appliance the skeleton fits.
schema_version: 1
category: generic
templates:
  - id: generic.set_and_start
    skeleton: [settings, start]
    settings: [1, 2]
    weight: 1
    task:
      - "Set {settings} and start the {appliance}."
      - "Start the {appliance} with {settings}."
  - id: generic.set_one_and_start
    skeleton: [set_part, start]
    weight: 0.5
    task:
      - "Switch the {part} to {value} and start the {appliance}."
  - id: generic.load_and_start
    skeleton: [load, settings, start]
    settings: [0, 2]
    weight: 2
    task:
      - "Put the {object} in the {location}, then start the {appliance}{with_settings}."
      - "Load the {object} into the {appliance} and start it{with_settings}."
  - id: generic.nudge_up
    skeleton: [adjust]
    adjust: {direction: up, steps: [1, 2]}
    weight: 0.3
    task:
      - "Move the {part} {steps} position(s) on, to {value}."
  - id: generic.nudge_down
    skeleton: [adjust]
    adjust: {direction: down, steps: [1, 2]}
    weight: 0.3
    task:
      - "Move the {part} {steps} position(s) back, to {value}."
