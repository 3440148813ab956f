schema_version: 1
id: dishwasher_00012
category: dishwasher
split: train
instance:
  seed: 0
  index: 12
  generator: mage-library 0.1.0
  style: integrated
  display_name: dishwasher
  specs: {Place settings: '13', Rated voltage: 220-240 V ~ 50 Hz, Connected load: 2200 W, Water supply pressure: 0.5-8
      bar (0.05-0.8 MPa), Energy efficiency class: D, Installation: fully integrated}
document: {id: manual_dishwasher_00012, brand: Tamura, model: TA-719N, language: en, source: 'mage-library 0.1.0
    (seed 0, index 12)', file: manual.pdf, page_count: 15}
pages:
- number: 1
  type: cover
  title: User manual
  file: pages/page-01.png
  text_file: pages/page-01.txt
  provenance: {page: 1, status: verified, by: mage-library}
- number: 2
  type: safety
  title: Safety information
  file: pages/page-02.png
  text_file: pages/page-02.txt
  provenance: {page: 2, status: verified, by: mage-library}
- number: 3
  type: safety
  title: Important safety instructions
  file: pages/page-03.png
  text_file: pages/page-03.txt
  provenance: {page: 3, status: verified, by: mage-library}
- number: 4
  type: safety
  title: Safety information
  file: pages/page-04.png
  text_file: pages/page-04.txt
  provenance: {page: 4, status: verified, by: mage-library}
- number: 5
  type: installation
  title: Setting up your appliance
  file: pages/page-05.png
  text_file: pages/page-05.txt
  provenance: {page: 5, status: verified, by: mage-library}
- number: 6
  type: product_overview
  title: Know your appliance
  file: pages/page-06.png
  text_file: pages/page-06.txt
  provenance: {page: 6, status: verified, by: mage-library}
- number: 7
  type: operating_instructions
  title: Using your appliance
  file: pages/page-07.png
  text_file: pages/page-07.txt
  provenance: {page: 7, status: verified, by: mage-library}
- number: 8
  type: operating_instructions
  title: Operation
  file: pages/page-08.png
  text_file: pages/page-08.txt
  provenance: {page: 8, status: verified, by: mage-library}
- number: 9
  type: operating_instructions
  title: Operating instructions
  file: pages/page-09.png
  text_file: pages/page-09.txt
  provenance: {page: 9, status: verified, by: mage-library}
- number: 10
  type: programs_settings
  title: Programme chart
  file: pages/page-10.png
  text_file: pages/page-10.txt
  provenance: {page: 10, status: verified, by: mage-library}
- number: 11
  type: programs_settings
  title: Settings table
  file: pages/page-11.png
  text_file: pages/page-11.txt
  provenance: {page: 11, status: verified, by: mage-library}
- number: 12
  type: cleaning_maintenance
  title: Cleaning
  file: pages/page-12.png
  text_file: pages/page-12.txt
  provenance: {page: 12, status: verified, by: mage-library}
- number: 13
  type: troubleshooting
  title: Fault finding
  file: pages/page-13.png
  text_file: pages/page-13.txt
  provenance: {page: 13, status: verified, by: mage-library}
- number: 14
  type: troubleshooting
  title: Fault finding
  file: pages/page-14.png
  text_file: pages/page-14.txt
  provenance: {page: 14, status: verified, by: mage-library}
- number: 15
  type: specifications
  title: Specifications
  file: pages/page-15.png
  text_file: pages/page-15.txt
  provenance: {page: 15, status: verified, by: mage-library}
parts:
- id: door
  name: door
  kind: door
  pages: [6, 7]
  layout: {face: front, x: 0.02, y: 0.02, w: 0.96, h: 0.96}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 7}
  states:
    type: binary
    initial: closed
    nodes:
    - {id: closed, label: closed}
    - {id: open, label: open}
    edges:
    - {from: closed, to: open, action: open}
    - from: open
      to: closed
      action: close
      requires: {lower_basket: pushed_in}
      message: push the lower basket back in before closing the door
- id: lower_basket
  name: lower basket
  kind: drawer
  pages: [6, 7]
  layout: {face: front, x: 0.06, y: 0.5, w: 0.88, h: 0.42, behind: door}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 7}
  states:
    type: binary
    initial: pushed_in
    nodes:
    - {id: pushed_in, label: pushed in}
    - {id: pulled_out, label: pulled out}
    edges:
    - from: pushed_in
      to: pulled_out
      action: pull
      requires: {door: open}
      message: open the door first
    - from: pulled_out
      to: pushed_in
      action: push
      requires: {door: open}
      message: open the door first
- id: power
  name: on/off/reset button
  kind: button
  pages: [6, 7]
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 7}
  states:
    type: binary
    initial: 'off'
    nodes:
    - {id: 'off', label: 'off'}
    - {id: 'on', label: 'on'}
    edges:
    - {from: 'off', to: 'on', action: press}
    - from: 'on'
      to: 'off'
      action: press
      effects:
        set: {status: idle}
  layout: {face: top, x: 0.124, y: 0.12, w: 0.08, h: 0.22}
- id: program
  name: program select button
  kind: button
  pages: [6, 8, 10]
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 8}
  states:
    type: discrete
    initial: eco
    nodes:
    - {id: eco, label: ECO, value: 227.0}
    - {id: intensive, label: Pots & Pans, value: 160.0}
    - {id: normal, label: 90 min, value: 90.0}
    - {id: quick, label: 30 min, value: 30.0}
    edges:
    - from: eco
      to: intensive
      action: press
      requires:
        status: &id001 [idle, finished]
      message: the programme cannot be changed while it runs; hold Start to cancel it first
    - from: intensive
      to: normal
      action: press
      requires:
        status: *id001
      message: the programme cannot be changed while it runs; hold Start to cancel it first
    - from: normal
      to: quick
      action: press
      requires:
        status: *id001
      message: the programme cannot be changed while it runs; hold Start to cancel it first
    - from: quick
      to: eco
      action: press
      requires:
        status: *id001
      message: the programme cannot be changed while it runs; hold Start to cancel it first
    unit: min
  layout: {face: top, x: 0.292, y: 0.12, w: 0.08, h: 0.22}
- id: extra_dry
  name: extra dry button
  kind: button
  pages: [6, 8]
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 8}
  states:
    type: binary
    initial: extra_dry_off
    nodes:
    - {id: extra_dry_off, label: normal drying}
    - {id: extra_dry_on, label: extra dry}
    edges:
    - from: extra_dry_off
      to: extra_dry_on
      action: press
      requires:
        status: *id001
      message: options cannot be changed while a programme runs
    - from: extra_dry_on
      to: extra_dry_off
      action: press
      requires:
        status: *id001
      message: options cannot be changed while a programme runs
  layout: {face: top, x: 0.46, y: 0.12, w: 0.08, h: 0.22}
- id: delay
  name: start delay key
  kind: button
  pages: [6, 8, 10]
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 8}
  states:
    type: discrete
    initial: no_delay
    nodes:
    - {id: no_delay, label: no delay}
    - {id: d3h, label: delay 3h}
    - {id: d6h, label: delay 6h}
    - {id: d9h, label: delay 9h}
    - {id: d12h, label: delay 12h}
    edges:
    - from: no_delay
      to: d3h
      action: press
      requires:
        status: *id001
      message: the delay can only be set before the programme starts
    - from: d3h
      to: d6h
      action: press
      requires:
        status: *id001
      message: the delay can only be set before the programme starts
    - from: d6h
      to: d9h
      action: press
      requires:
        status: *id001
      message: the delay can only be set before the programme starts
    - from: d9h
      to: d12h
      action: press
      requires:
        status: *id001
      message: the delay can only be set before the programme starts
    - from: d12h
      to: no_delay
      action: press
      requires:
        status: *id001
      message: the delay can only be set before the programme starts
  layout: {face: top, x: 0.628, y: 0.12, w: 0.08, h: 0.22}
- id: start
  name: start button
  kind: button
  pages: [6, 9]
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 9}
  states:
    type: momentary
    edges:
    - action: press
      when: {status: idle}
      effects:
        set: {status: paused}
    - action: hold
      duration: 3s
      when:
        status: [running, paused, finished]
      effects:
        set: {status: idle}
  layout: {face: top, x: 0.796, y: 0.12, w: 0.08, h: 0.22}
variables:
- id: status
  name: status
  type: enum
  values: [idle, running, paused, finished]
  initial: idle
  provenance: {status: verified, by: mage-library}
logic:
  interlocks:
  - id: panel_hidden_door_closed
    when: {door: closed}
    blocks:
      all_except: [door, lower_basket]
    message: the control panel is on the top edge of the door; open the door to reach it
    provenance: {status: verified, by: mage-library}
  - id: power_off_blocks_keys
    when: {power: 'off'}
    blocks:
      all_except: [power, door, lower_basket]
    message: the dishwasher is off; press the on/off button first
    provenance: {status: verified, by: mage-library}
  rules:
  - id: door_open_interrupts
    when: {door: open, status: running}
    set: {status: paused}
    provenance: {status: verified, by: mage-library}
  - id: door_closed_continues
    when: {door: closed, status: paused}
    set: {status: running}
    provenance: {status: verified, by: mage-library}
  program:
    status: status
    duration: {part: program}
    on_finish:
      set: {status: finished}
objects:
- id: pots
  name: frying pan
  initial: counter
  locations: [counter, lower_rack]
- id: glasses
  name: mugs
  initial: counter
  locations: [counter, upper_basket]
locations:
- {id: counter, name: kitchen counter}
- id: lower_rack
  name: lower rack space
  access: {door: open, lower_basket: pulled_out}
  inside: true
- id: upper_basket
  name: top rack
  access: {door: open}
  inside: true
appearance:
  shape: box
  size: [0.6, 0.589, 0.817]
  color: '#e6e6e6'
  panel: top
