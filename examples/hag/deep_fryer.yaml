schema_version: 1
id: deep_fryer_00012
category: deep_fryer
split: train
instance:
  seed: 0
  index: 12
  generator: mage-library 0.1.0
  style: mechanical
  display_name: deep fryer
  specs: {Rated power: 1600 W, Rated voltage: 120 V ~ 60 Hz, Oil capacity: 1.0 L, Food capacity: 0.4 kg, Thermostat range: 150-190
      °C}
document: {id: manual_deep_fryer_00012, brand: Wexford, model: WE-737F, language: en, source: 'mage-library 0.1.0
    (seed 0, index 12)', file: manual.pdf, page_count: 14}
pages:
- number: 1
  type: cover
  title: User manual
  file: pages/page-01.png
  text_file: pages/page-01.txt
  provenance: {page: 1, status: verified, by: mage-library}
- number: 2
  type: safety
  title: For your safety
  file: pages/page-02.png
  text_file: pages/page-02.txt
  provenance: {page: 2, status: verified, by: mage-library}
- number: 3
  type: safety
  title: Safety information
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
  title: Product overview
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
  title: How to use
  file: pages/page-08.png
  text_file: pages/page-08.txt
  provenance: {page: 8, status: verified, by: mage-library}
- number: 9
  type: programs_settings
  title: Cooking guide
  file: pages/page-09.png
  text_file: pages/page-09.txt
  provenance: {page: 9, status: verified, by: mage-library}
- number: 10
  type: programs_settings
  title: Cooking guide
  file: pages/page-10.png
  text_file: pages/page-10.txt
  provenance: {page: 10, status: verified, by: mage-library}
- number: 11
  type: cleaning_maintenance
  title: Care and cleaning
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
  type: troubleshooting
  title: Problems and solutions
  file: pages/page-13.png
  text_file: pages/page-13.txt
  provenance: {page: 13, status: verified, by: mage-library}
- number: 14
  type: specifications
  title: Technical specifications
  file: pages/page-14.png
  text_file: pages/page-14.txt
  provenance: {page: 14, status: verified, by: mage-library}
parts:
- id: lid
  name: filter lid
  kind: lid
  pages: [6, 7]
  layout: {face: top, x: 0.08, y: 0.08, w: 0.84, h: 0.72}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 7}
  states:
    type: binary
    initial: closed
    nodes:
    - {id: closed, label: closed}
    - {id: open, label: open}
    edges:
    - {from: open, to: closed, action: close, irreversible: true}
- id: lid_release
  name: lid release button
  kind: button
  pages: [6, 7]
  layout: {face: top, x: 0.4, y: 0.84, w: 0.2, h: 0.1}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 7}
  states:
    type: momentary
    edges:
    - action: press
      when: {lid: closed}
      effects:
        set: {lid: open}
- id: power
  name: on/off switch
  kind: switch
  pages: [6, 7]
  layout: {face: front, x: 0.44, y: 0.34, w: 0.12, h: 0.16}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 7}
  states:
    type: binary
    initial: 'off'
    nodes:
    - {id: 'off', label: O}
    - {id: 'on', label: I}
    edges:
    - {from: 'off', to: 'on', action: toggle}
    - {from: 'on', to: 'off', action: toggle}
- id: thermostat
  name: thermostat knob
  kind: knob
  pages: [6, 7, 9]
  layout: {face: front, x: 0.12, y: 0.3, w: 0.18, h: 0.24}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 7}
  states:
    type: continuous
    quantity: oil temperature
    unit: °C
    initial: oil_temperature_2
    nodes:
    - {id: oil_temperature_0, label: 150°C, value: 150, angle: 0}
    - {id: oil_temperature_1, label: 160°C, value: 160, angle: 36}
    - {id: oil_temperature_2, label: 170°C, value: 170, angle: 72}
    - {id: oil_temperature_3, label: 180°C, value: 180, angle: 108}
    - {id: oil_temperature_4, label: 190°C, value: 190, angle: 144}
    edges:
    - {from: oil_temperature_0, to: oil_temperature_1, action: rotate, direction: clockwise, angle: 36}
    - {from: oil_temperature_1, to: oil_temperature_0, action: rotate, direction: counterclockwise, angle: 36}
    - {from: oil_temperature_1, to: oil_temperature_2, action: rotate, direction: clockwise, angle: 36}
    - {from: oil_temperature_2, to: oil_temperature_1, action: rotate, direction: counterclockwise, angle: 36}
    - {from: oil_temperature_2, to: oil_temperature_3, action: rotate, direction: clockwise, angle: 36}
    - {from: oil_temperature_3, to: oil_temperature_2, action: rotate, direction: counterclockwise, angle: 36}
    - {from: oil_temperature_3, to: oil_temperature_4, action: rotate, direction: clockwise, angle: 36}
    - {from: oil_temperature_4, to: oil_temperature_3, action: rotate, direction: counterclockwise, angle: 36}
- id: timer
  name: timer dial
  kind: knob
  pages: [6, 8, 9]
  layout: {face: front, x: 0.7, y: 0.3, w: 0.18, h: 0.24}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 8}
  states:
    type: continuous
    quantity: time
    unit: min
    initial: time_0
    nodes:
    - {id: time_0, label: 0min, value: 0, angle: 0.0}
    - {id: time_1, label: 2min, value: 2, angle: 30.0}
    - {id: time_2, label: 4min, value: 4, angle: 60.0}
    - {id: time_3, label: 6min, value: 6, angle: 90.0}
    - {id: time_4, label: 8min, value: 8, angle: 120.0}
    - {id: time_5, label: 10min, value: 10, angle: 150.0}
    - {id: time_6, label: 12min, value: 12, angle: 180.0}
    - {id: time_7, label: 14min, value: 14, angle: 210.0}
    - {id: time_8, label: 16min, value: 16, angle: 240.0}
    - {id: time_9, label: 18min, value: 18, angle: 270.0}
    - {id: time_10, label: 20min, value: 20, angle: 300.0}
    edges:
    - {from: time_0, to: time_1, action: rotate, direction: clockwise, angle: 30.0}
    - {from: time_1, to: time_0, action: rotate, direction: counterclockwise, angle: 30.0}
    - {from: time_1, to: time_2, action: rotate, direction: clockwise, angle: 30.0}
    - {from: time_2, to: time_1, action: rotate, direction: counterclockwise, angle: 30.0}
    - {from: time_2, to: time_3, action: rotate, direction: clockwise, angle: 30.0}
    - {from: time_3, to: time_2, action: rotate, direction: counterclockwise, angle: 30.0}
    - {from: time_3, to: time_4, action: rotate, direction: clockwise, angle: 30.0}
    - {from: time_4, to: time_3, action: rotate, direction: counterclockwise, angle: 30.0}
    - {from: time_4, to: time_5, action: rotate, direction: clockwise, angle: 30.0}
    - {from: time_5, to: time_4, action: rotate, direction: counterclockwise, angle: 30.0}
    - {from: time_5, to: time_6, action: rotate, direction: clockwise, angle: 30.0}
    - {from: time_6, to: time_5, action: rotate, direction: counterclockwise, angle: 30.0}
    - {from: time_6, to: time_7, action: rotate, direction: clockwise, angle: 30.0}
    - {from: time_7, to: time_6, action: rotate, direction: counterclockwise, angle: 30.0}
    - {from: time_7, to: time_8, action: rotate, direction: clockwise, angle: 30.0}
    - {from: time_8, to: time_7, action: rotate, direction: counterclockwise, angle: 30.0}
    - {from: time_8, to: time_9, action: rotate, direction: clockwise, angle: 30.0}
    - {from: time_9, to: time_8, action: rotate, direction: counterclockwise, angle: 30.0}
    - {from: time_9, to: time_10, action: rotate, direction: clockwise, angle: 30.0}
    - {from: time_10, to: time_9, action: rotate, direction: counterclockwise, angle: 30.0}
- id: basket
  name: basket handle
  kind: handle
  pages: [6, 8]
  layout: {face: side, x: 0.3, y: 0.2, w: 0.4, h: 0.14}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 8}
  states:
    type: binary
    initial: raised
    nodes:
    - {id: raised, label: basket raised}
    - {id: lowered, label: basket in oil}
    edges:
    - from: raised
      to: lowered
      action: lower
      requires: {lid: closed}
      message: close the lid before lowering the basket into the oil
    - {from: lowered, to: raised, action: lift}
variables:
- id: status
  name: status
  type: enum
  values: [idle, running, finished]
  initial: idle
  provenance: {status: verified, by: mage-library}
logic:
  rules:
  - id: timer_runs
    when:
      timer: {not: time_0}
      status: [idle, finished]
    set: {status: running}
    provenance: {status: verified, by: mage-library}
  - id: timer_back_to_zero
    when: {timer: time_0, status: running}
    set: {status: idle}
    provenance: {status: verified, by: mage-library}
  program:
    status: status
    duration: {part: timer}
    on_finish:
      set: {status: finished, timer: time_0}
objects:
- id: chicken
  name: chicken pieces
  initial: counter
  locations: [counter, fry_basket]
locations:
- {id: counter, name: tray}
- id: fry_basket
  name: basket
  access: {basket: raised, lid: open}
  inside: true
appearance:
  shape: box
  size: [0.26, 0.33, 0.24]
  color: '#2f3e4e'
  panel: front
  viewing_window: true
