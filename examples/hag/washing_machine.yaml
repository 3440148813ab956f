schema_version: 2
id: washing_machine_00012
category: washing_machine
split: train
instance:
  seed: 0
  index: 12
  generator: mage-library 0.1.0
  style: dial_off
  display_name: washing machine
  specs: {Washing capacity: 8 kg, Maximum spin speed: 1600 rpm, Rated voltage: 220-240 V ~ 50 Hz, Rated power: 1800
      W, Water pressure: 0.05-0.8 MPa, Dimensions W x D x H: 595 x 609 x 847 mm, Energy efficiency class: C}
document: {id: manual_washing_machine_00012, brand: Lumea, model: LU-193G, language: en, source: 'mage-library 0.1.0
    (seed 0, index 12)', file: manual.pdf, page_count: 15}
pages:
- number: 1
  type: cover
  title: Instruction manual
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
  title: For your safety
  file: pages/page-03.png
  text_file: pages/page-03.txt
  provenance: {page: 3, status: verified, by: mage-library}
- number: 4
  type: safety
  title: Safety warnings
  file: pages/page-04.png
  text_file: pages/page-04.txt
  provenance: {page: 4, status: verified, by: mage-library}
- number: 5
  type: installation
  title: Before first use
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
  title: Using your appliance
  file: pages/page-08.png
  text_file: pages/page-08.txt
  provenance: {page: 8, status: verified, by: mage-library}
- number: 9
  type: operating_instructions
  title: Using your appliance
  file: pages/page-09.png
  text_file: pages/page-09.txt
  provenance: {page: 9, status: verified, by: mage-library}
- number: 10
  type: operating_instructions
  title: Operation
  file: pages/page-10.png
  text_file: pages/page-10.txt
  provenance: {page: 10, status: verified, by: mage-library}
- number: 11
  type: programs_settings
  title: Cooking guide
  file: pages/page-11.png
  text_file: pages/page-11.txt
  provenance: {page: 11, status: verified, by: mage-library}
- number: 12
  type: cleaning_maintenance
  title: Cleaning and care
  file: pages/page-12.png
  text_file: pages/page-12.txt
  provenance: {page: 12, status: verified, by: mage-library}
- number: 13
  type: troubleshooting
  title: Before calling for service
  file: pages/page-13.png
  text_file: pages/page-13.txt
  provenance: {page: 13, status: verified, by: mage-library}
- number: 14
  type: troubleshooting
  title: Troubleshooting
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
  name: loading door
  kind: door
  pages: [6, 7]
  layout: {face: front, x: 0.2, y: 0.3, w: 0.6, h: 0.6}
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
    - {from: open, to: closed, action: close}
- id: detergent_drawer
  name: detergent dispenser
  kind: drawer
  pages: [6, 7]
  layout: {face: front, x: 0.03, y: 0.04, w: 0.24, h: 0.11}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 7}
  states:
    type: binary
    initial: pushed_in
    nodes:
    - {id: pushed_in, label: pushed in}
    - {id: pulled_out, label: pulled out}
    edges:
    - {from: pushed_in, to: pulled_out, action: pull}
    - {from: pulled_out, to: pushed_in, action: push}
- id: program_dial
  name: programme dial
  kind: dial
  pages: [6, 8, 11]
  layout: {face: front, x: 0.31, y: 0.03, w: 0.13, h: 0.13}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 8}
  states:
    type: discrete
    initial: 'off'
    nodes:
    - {id: 'off', label: 'Off', angle: 0, value: 0.0}
    - {id: eco, label: Eco, angle: 30, value: 215.0}
    - {id: synthetics, label: Synthetics, angle: 60, value: 112.0}
    - {id: mixed, label: Mixed Load, angle: 90, value: 95.0}
    - {id: wool, label: Wool/Handwash, angle: 120, value: 48.0}
    - {id: quick, label: Quick 15, angle: 150, value: 15.0}
    - {id: bedding, label: Bedding, angle: 180, value: 100.0}
    edges:
    - from: 'off'
      to: eco
      action: rotate
      direction: clockwise
      angle: 30
      requires:
        status: &id001 [idle, paused, finished]
      message: pause the programme before turning the dial
    - from: eco
      to: 'off'
      action: rotate
      direction: counterclockwise
      angle: 30
      requires:
        status: *id001
      message: pause the programme before turning the dial
    - from: eco
      to: synthetics
      action: rotate
      direction: clockwise
      angle: 30
      requires:
        status: *id001
      message: pause the programme before turning the dial
    - from: synthetics
      to: eco
      action: rotate
      direction: counterclockwise
      angle: 30
      requires:
        status: *id001
      message: pause the programme before turning the dial
    - from: synthetics
      to: mixed
      action: rotate
      direction: clockwise
      angle: 30
      requires:
        status: *id001
      message: pause the programme before turning the dial
    - from: mixed
      to: synthetics
      action: rotate
      direction: counterclockwise
      angle: 30
      requires:
        status: *id001
      message: pause the programme before turning the dial
    - from: mixed
      to: wool
      action: rotate
      direction: clockwise
      angle: 30
      requires:
        status: *id001
      message: pause the programme before turning the dial
    - from: wool
      to: mixed
      action: rotate
      direction: counterclockwise
      angle: 30
      requires:
        status: *id001
      message: pause the programme before turning the dial
    - from: wool
      to: quick
      action: rotate
      direction: clockwise
      angle: 30
      requires:
        status: *id001
      message: pause the programme before turning the dial
    - from: quick
      to: wool
      action: rotate
      direction: counterclockwise
      angle: 30
      requires:
        status: *id001
      message: pause the programme before turning the dial
    - from: quick
      to: bedding
      action: rotate
      direction: clockwise
      angle: 30
      requires:
        status: *id001
      message: pause the programme before turning the dial
    - from: bedding
      to: quick
      action: rotate
      direction: counterclockwise
      angle: 30
      requires:
        status: *id001
      message: pause the programme before turning the dial
    unit: min
- id: display
  name: digital display
  kind: display
  pages: [6, 8]
  layout: {face: front, x: 0.55, y: 0.14, w: 0.3, h: 0.1}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 8}
  shows: [program_dial, temperature, spin_speed, delay, status]
  lit:
    program_dial: {not: 'off'}
  states: {type: display}
- id: temperature
  name: temperature button
  kind: button
  pages: [6, 9, 11]
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 9}
  states:
    type: discrete
    initial: t40
    nodes:
    - {id: cold, label: Cold}
    - {id: t20, label: 20°C}
    - {id: t30, label: 30°C}
    - {id: t40, label: 40°C}
    - {id: t60, label: 60°C}
    - {id: t90, label: 90°C}
    edges:
    - from: cold
      to: t20
      action: press
      requires:
        status: *id001
      message: settings can only be changed while the machine is stopped or paused
    - from: t20
      to: t30
      action: press
      requires:
        status: *id001
      message: settings can only be changed while the machine is stopped or paused
    - from: t30
      to: t40
      action: press
      requires:
        status: *id001
      message: settings can only be changed while the machine is stopped or paused
    - from: t40
      to: t60
      action: press
      requires:
        status: *id001
      message: settings can only be changed while the machine is stopped or paused
    - from: t60
      to: t90
      action: press
      requires:
        status: *id001
      message: settings can only be changed while the machine is stopped or paused
    - from: t90
      to: cold
      action: press
      requires:
        status: *id001
      message: settings can only be changed while the machine is stopped or paused
  layout: {face: front, x: 0.49, y: 0.06, w: 0.07, h: 0.06}
- id: spin
  name: spin speed button
  kind: button
  pages: [6, 9]
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 9}
  states:
    type: momentary
    edges:
    - action: press
      requires:
        status: *id001
      effects: {inc: spin_speed}
      message: settings can only be changed while the machine is stopped or paused
    max_presses: 2
  layout: {face: front, x: 0.62, y: 0.06, w: 0.07, h: 0.06}
- id: delay
  name: delay end button
  kind: button
  pages: [6, 10, 11]
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 10}
  states:
    type: discrete
    initial: no_delay
    nodes:
    - {id: no_delay, label: no delay, display: ''}
    - {id: d3h, label: 3h, display: +3H}
    - {id: d6h, label: 6h, display: +6H}
    - {id: d9h, label: 9h, display: +9H}
    edges:
    - from: no_delay
      to: d3h
      action: press
      requires:
        status: &id002 [idle, finished]
      message: the delay can only be set before the programme starts
    - from: d3h
      to: d6h
      action: press
      requires:
        status: *id002
      message: the delay can only be set before the programme starts
    - from: d6h
      to: d9h
      action: press
      requires:
        status: *id002
      message: the delay can only be set before the programme starts
    - from: d9h
      to: no_delay
      action: press
      requires:
        status: *id002
      message: the delay can only be set before the programme starts
  layout: {face: front, x: 0.75, y: 0.06, w: 0.07, h: 0.06}
- id: start_pause
  name: start/pause button
  kind: button
  pages: [6, 10]
  layout: {face: front, x: 0.88, y: 0.06, w: 0.07, h: 0.06}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 10}
  states:
    type: momentary
    edges:
    - action: press
      when: {status: running}
      effects:
        set: {status: paused}
    - action: press
      when: {status: paused}
      requires: {door: closed}
      message: close the door before resuming
      effects:
        set: {status: running}
    - action: press
      when:
        status: [idle, finished]
      requires:
        door: closed
        program_dial: {not: 'off'}
      message: close the door and select a programme first
      effects:
        set: {status: running}
variables:
- id: status
  name: status
  type: enum
  values: [idle, running, paused, finished]
  initial: idle
  provenance: {status: verified, by: mage-library}
- id: spin_speed
  name: spin speed
  type: number
  min: 1200
  max: 1600
  step: 200
  unit: rpm
  at_end: wrap
  initial: 1600
  provenance: {status: verified, by: mage-library}
logic:
  interlocks:
  - id: dial_off_blocks_keys
    when: {program_dial: 'off'}
    blocks:
      all_except: [program_dial, door, detergent_drawer]
    message: the machine is off; turn the programme dial to a programme first
    provenance: {status: verified, by: mage-library}
  - id: door_locked_while_running
    when: {status: running}
    blocks:
      parts: [door]
    message: the door is locked while a programme runs; press Start/Pause and wait for the lock to release
    provenance: {status: verified, by: mage-library}
  rules:
  - id: dial_off_cancels
    when:
      program_dial: 'off'
      status: [paused, finished]
    set: {status: idle}
    provenance: {status: verified, by: mage-library}
  - id: door_open_clears_end
    when: {door: open, status: finished}
    set: {status: idle}
    provenance: {status: verified, by: mage-library}
  program:
    status: status
    duration: {part: program_dial}
    on_finish:
      set: {status: finished}
objects:
- id: laundry
  name: load of laundry
  initial: laundry_basket
  locations: [laundry_basket, drum]
locations:
- {id: laundry_basket, name: laundry basket}
- id: drum
  name: wash drum
  access: {door: open}
  inside: true
appearance:
  shape: box
  size: [0.595, 0.609, 0.847]
  panel: top
  color: '#f5f5f3'
  door_shape: round
