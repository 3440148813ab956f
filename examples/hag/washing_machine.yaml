schema_version: 1
id: washing_machine_00013
category: washing_machine
split: train
instance:
  seed: 0
  index: 13
  generator: mage-library 0.1.0
  style: top_loader
  display_name: washing machine
  specs: {Washing capacity: 8.5 kg, Maximum spin speed: 1000 rpm, Rated voltage: 220-240 V ~ 50 Hz, Rated power: 1800
      W, Water pressure: 0.05-0.8 MPa, Dimensions W x D x H: 601 x 574 x 962 mm}
document: {id: manual_washing_machine_00013, brand: Morrow, model: MO-432H, language: en, source: 'mage-library
    0.1.0 (seed 0, index 13)', file: manual.pdf, page_count: 13}
pages:
- number: 1
  type: cover
  title: Owner's manual
  file: pages/page-01.png
  text_file: pages/page-01.txt
  provenance: {page: 1, status: verified, by: mage-library}
- number: 2
  type: safety
  title: Important safety instructions
  file: pages/page-02.png
  text_file: pages/page-02.txt
  provenance: {page: 2, status: verified, by: mage-library}
- number: 3
  type: installation
  title: Before first use
  file: pages/page-03.png
  text_file: pages/page-03.txt
  provenance: {page: 3, status: verified, by: mage-library}
- number: 4
  type: installation
  title: Before first use
  file: pages/page-04.png
  text_file: pages/page-04.txt
  provenance: {page: 4, status: verified, by: mage-library}
- number: 5
  type: product_overview
  title: Know your appliance
  file: pages/page-05.png
  text_file: pages/page-05.txt
  provenance: {page: 5, status: verified, by: mage-library}
- number: 6
  type: operating_instructions
  title: How to use
  file: pages/page-06.png
  text_file: pages/page-06.txt
  provenance: {page: 6, status: verified, by: mage-library}
- number: 7
  type: operating_instructions
  title: Operating instructions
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
  title: How to use
  file: pages/page-09.png
  text_file: pages/page-09.txt
  provenance: {page: 9, status: verified, by: mage-library}
- number: 10
  type: programs_settings
  title: Settings table
  file: pages/page-10.png
  text_file: pages/page-10.txt
  provenance: {page: 10, status: verified, by: mage-library}
- number: 11
  type: cleaning_maintenance
  title: Cleaning
  file: pages/page-11.png
  text_file: pages/page-11.txt
  provenance: {page: 11, status: verified, by: mage-library}
- number: 12
  type: troubleshooting
  title: Before calling for service
  file: pages/page-12.png
  text_file: pages/page-12.txt
  provenance: {page: 12, status: verified, by: mage-library}
- number: 13
  type: specifications
  title: Specifications
  file: pages/page-13.png
  text_file: pages/page-13.txt
  provenance: {page: 13, status: verified, by: mage-library}
parts:
- id: lid
  name: washer lid
  kind: lid
  pages: [5, 6]
  layout: {face: top, x: 0.08, y: 0.3, w: 0.84, h: 0.64}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 6}
  states:
    type: binary
    initial: closed
    nodes:
    - {id: closed, label: closed}
    - {id: open, label: open}
    edges:
    - {from: closed, to: open, action: open}
    - {from: open, to: closed, action: close}
- id: power
  name: on/off button
  kind: button
  pages: [5, 6]
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 6}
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
  layout: {face: top, x: 0.0767, y: 0.05, w: 0.08, h: 0.16}
- id: program
  name: program button
  kind: button
  pages: [5, 7, 10]
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 7}
  states:
    type: discrete
    initial: fuzzy
    nodes:
    - {id: fuzzy, label: Fuzzy, value: 52.0}
    - {id: blanket, label: Bulky, value: 65.0}
    - {id: quick, label: Speed Wash, value: 29.0}
    - {id: super_clean, label: Super Clean, value: 75.0}
    - {id: soak, label: Soak Wash, value: 90.0}
    edges:
    - from: fuzzy
      to: blanket
      action: press
      requires:
        status: &id001 [idle, paused, finished]
      message: settings can only be changed while the machine is stopped or paused
    - from: blanket
      to: quick
      action: press
      requires:
        status: *id001
      message: settings can only be changed while the machine is stopped or paused
    - from: quick
      to: super_clean
      action: press
      requires:
        status: *id001
      message: settings can only be changed while the machine is stopped or paused
    - from: super_clean
      to: soak
      action: press
      requires:
        status: *id001
      message: settings can only be changed while the machine is stopped or paused
    - from: soak
      to: fuzzy
      action: press
      requires:
        status: *id001
      message: settings can only be changed while the machine is stopped or paused
    unit: min
  layout: {face: top, x: 0.23, y: 0.05, w: 0.08, h: 0.16}
- id: display
  name: display
  kind: display
  pages: [5, 7]
  layout: {face: top, x: 0.35, y: 0.215, w: 0.3, h: 0.075}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 7}
  shows: [program, spin, delay, status, child_lock]
  lit: {power: 'on'}
  states: {type: display}
- id: spin
  name: spin button
  kind: button
  pages: [5, 8, 10]
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 8}
  states:
    type: discrete
    initial: s1000
    nodes:
    - {id: no_spin, label: no spin}
    - {id: s400, label: 400 rpm}
    - {id: s600, label: 600 rpm}
    - {id: s1000, label: 1000 rpm}
    edges:
    - from: no_spin
      to: s400
      action: press
      requires:
        status: *id001
      message: settings can only be changed while the machine is stopped or paused
    - from: s400
      to: s600
      action: press
      requires:
        status: *id001
      message: settings can only be changed while the machine is stopped or paused
    - from: s600
      to: s1000
      action: press
      requires:
        status: *id001
      message: settings can only be changed while the machine is stopped or paused
    - from: s1000
      to: no_spin
      action: press
      requires:
        status: *id001
      message: settings can only be changed while the machine is stopped or paused
  layout: {face: top, x: 0.3833, y: 0.05, w: 0.08, h: 0.16}
- id: delay
  name: delay start button
  kind: button
  pages: [5, 8, 10]
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 8}
  states:
    type: discrete
    initial: no_delay
    nodes:
    - {id: no_delay, label: no delay, display: ''}
    - {id: d3h, label: 3h, display: +3H}
    - {id: d6h, label: 6h, display: +6H}
    - {id: d12h, label: 12h, display: +12H}
    - {id: d18h, label: 18h, display: +18H}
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
      to: d12h
      action: press
      requires:
        status: *id002
      message: the delay can only be set before the programme starts
    - from: d12h
      to: d18h
      action: press
      requires:
        status: *id002
      message: the delay can only be set before the programme starts
    - from: d18h
      to: no_delay
      action: press
      requires:
        status: *id002
      message: the delay can only be set before the programme starts
  layout: {face: top, x: 0.5367, y: 0.05, w: 0.08, h: 0.16}
- id: child_lock_button
  name: child lock button
  kind: button
  pages: [5, 9]
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 9}
  states:
    type: momentary
    edges:
    - action: hold
      duration: 5s
      when: {child_lock: 'off'}
      effects:
        set: {child_lock: 'on'}
    - action: hold
      duration: 5s
      when: {child_lock: 'on'}
      effects:
        set: {child_lock: 'off'}
  layout: {face: top, x: 0.69, y: 0.05, w: 0.08, h: 0.16}
- id: start_pause
  name: start button
  kind: button
  pages: [5, 9]
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 9}
  states:
    type: momentary
    edges:
    - action: press
      when: {status: running}
      effects:
        set: {status: paused}
    - action: press
      when: {status: paused}
      requires: {lid: closed}
      message: close the lid before resuming
      effects:
        set: {status: running}
    - action: press
      when:
        status: [idle, finished]
      requires: {lid: closed}
      message: close the lid first
      effects:
        set: {status: running}
  layout: {face: top, x: 0.8433, y: 0.05, w: 0.08, h: 0.16}
variables:
- id: status
  name: status
  type: enum
  values: [idle, running, paused, finished]
  initial: idle
  provenance: {status: verified, by: mage-library}
- id: child_lock
  name: child lock
  type: enum
  values: ['off', 'on']
  initial: 'off'
  provenance: {status: verified, by: mage-library}
logic:
  interlocks:
  - id: power_off_blocks_keys
    when: {power: 'off'}
    blocks:
      all_except: [power, lid]
    message: the washer is off; press the power button first
    provenance: {status: verified, by: mage-library}
  - id: child_lock_blocks_keys
    when: {child_lock: 'on'}
    blocks:
      all_except: [child_lock_button, power, lid]
    message: the child lock is on; hold the lock button to release it
    provenance: {status: verified, by: mage-library}
  rules:
  - id: lid_open_pauses
    when: {lid: open, status: running}
    set: {status: paused}
    provenance: {status: verified, by: mage-library}
  - id: lid_open_clears_end
    when: {lid: open, status: finished}
    set: {status: idle}
    provenance: {status: verified, by: mage-library}
  program:
    status: status
    duration: {part: program}
    on_finish:
      set: {status: finished}
objects:
- id: laundry
  name: load of laundry
  initial: laundry_basket
  locations: [laundry_basket, drum]
locations:
- {id: laundry_basket, name: clothes basket}
- id: drum
  name: spin basket
  access: {lid: open}
  inside: true
appearance:
  shape: box
  size: [0.601, 0.574, 0.962]
  panel: back
  color: '#3a3d42'
  door_shape: rectangle
