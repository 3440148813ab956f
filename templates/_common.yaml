schema_version: 1
category: common
templates:
  - id: common.set_one
    skeleton: [set_part]
    weight: 0.5
    task:
      - "Set the {part} to {value}."
      - "Turn the {part} to {value} on the {appliance}."
      - "Put the {part} of the {appliance} on {value}."
  - id: common.set_several
    skeleton: [settings]
    settings: [2, 3]
    weight: 0.5
    task:
      - "Set up the {appliance} with {settings}."
      - "Adjust the {appliance} so that it has {settings}."
  - id: common.toggle
    skeleton: [toggle]
    weight: 0.3
    task:
      - "Switch the {part} to {value}."
      - "Make sure the {part} is {value}."
  - id: common.load
    skeleton: [load]
    weight: 0.5
    task:
      - "Put the {object} into the {location} of the {appliance}."
      - "Move the {object} from the {source} to the {location}."
  - id: common.run_program
    skeleton: [settings, duration, start]
    settings: [0, 2]
    weight: 1
    task:
      - "Start the {appliance} for {duration}{with_settings}."
      - "Run the {appliance} for {duration}{with_settings}."
  - id: common.full_cycle
    skeleton: [load, settings, duration, start, wait, unload]
    settings: [0, 2]
    weight: 6
    task:
      - "Put the {object} in the {appliance}, run it for {duration}{with_settings}, and take the {object} out when it is done."
      - "Use the {appliance} on the {object} for {duration}{with_settings}; afterwards put the {object} back on the {source}."
  - id: common.load_and_run
    skeleton: [load, settings, duration, start, wait]
    settings: [0, 2]
    weight: 3
    task:
      - "Place the {object} in the {location}, then run the {appliance} for {duration}{with_settings} until it finishes."
      - "Process the {object} in the {appliance} for {duration}{with_settings} and wait until it is done."
  - id: common.lock
    skeleton: [lock]
    weight: 0.3
    task:
      - "Turn on the {lock}."
      - "Lock the controls of the {appliance} with the {lock}."
  - id: common.unlock_and_set
    skeleton: [unlock, settings]
    settings: [1, 1]
    weight: 0.3
    task:
      - "Release the {lock} and set {settings}."
  - id: common.open
    skeleton: [open_access]
    weight: 0.2
    task:
      - "Get the {part} to {value}."
  - id: common.close
    skeleton: [open_access, close_access]
    weight: 0.1
    task:
      - "Set the {part} to {value} and back again."
  - id: common.fixed_cycle
    skeleton: [load, settings, start, wait, unload]
    settings: [0, 2]
    weight: 3
    task:
      - "Put the {object} in the {appliance}, start it{with_settings}, and take the {object} out when it has finished."
      - "Run the {appliance} on the {object}{with_settings}; when it is done, put the {object} back on the {source}."
  - id: common.fixed_run
    skeleton: [load, settings, start, wait]
    settings: [0, 2]
    weight: 2
    task:
      - "Place the {object} in the {location} and run the {appliance}{with_settings} until it finishes."
  - id: common.start_and_wait
    skeleton: [settings, start, wait]
    settings: [1, 2]
    weight: 1
    task:
      - "Run the {appliance}{with_settings} and wait until it is finished."
