schema_version: 1
id: clothes_dryer_00012
category: clothes_dryer
split: train
instance:
  seed: 0
  index: 12
  generator: mage-library 0.1.0
  style: vented_mechanical
  display_name: tumble dryer
  specs: {Drying capacity: 7 kg, Rated voltage: 220-240 V ~ 50 Hz, Dimensions (H x W x D): 84.5 x 59.8 x 54.0 cm,
    Type: vented, Rated power: 2500 W, Energy efficiency class: B, Maximum drying time: 100 min, Noise level: 64
      dB(A)}
document: {id: manual_clothes_dryer_00012, brand: Nordvik, model: NO-867L, language: en, source: 'mage-library 0.1.0
    (seed 0, index 12)', file: manual.pdf, page_count: 11}
pages:
- number: 1
  type: cover
  title: Instruction manual
  file: pages/page-01.png
  text_file: pages/page-01.txt
  provenance: {page: 1, status: verified, by: mage-library}
- number: 2
  type: safety
  title: Safety warnings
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
  type: product_overview
  title: Product overview
  file: pages/page-04.png
  text_file: pages/page-04.txt
  provenance: {page: 4, status: verified, by: mage-library}
- number: 5
  type: operating_instructions
  title: Operating instructions
  file: pages/page-05.png
  text_file: pages/page-05.txt
  provenance: {page: 5, status: verified, by: mage-library}
- number: 6
  type: operating_instructions
  title: Using your appliance
  file: pages/page-06.png
  text_file: pages/page-06.txt
  provenance: {page: 6, status: verified, by: mage-library}
- number: 7
  type: programs_settings
  title: Cooking guide
  file: pages/page-07.png
  text_file: pages/page-07.txt
  provenance: {page: 7, status: verified, by: mage-library}
- number: 8
  type: cleaning_maintenance
  title: Maintenance
  file: pages/page-08.png
  text_file: pages/page-08.txt
  provenance: {page: 8, status: verified, by: mage-library}
- number: 9
  type: troubleshooting
  title: Before calling for service
  file: pages/page-09.png
  text_file: pages/page-09.txt
  provenance: {page: 9, status: verified, by: mage-library}
- number: 10
  type: troubleshooting
  title: Troubleshooting
  file: pages/page-10.png
  text_file: pages/page-10.txt
  provenance: {page: 10, status: verified, by: mage-library}
- number: 11
  type: specifications
  title: Product data
  file: pages/page-11.png
  text_file: pages/page-11.txt
  provenance: {page: 11, status: verified, by: mage-library}
parts:
- id: door
  name: loading door
  kind: door
  pages: [4, 5]
  layout: {face: front, x: 0.2, y: 0.24, w: 0.6, h: 0.66}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 5}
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
      requires:
        lint_filter: in
        towels: {not: 'held:drum'}
      message: push the lint filter back in and clear the door opening before closing
- id: timer
  name: drying time dial
  kind: dial
  pages: [4, 5, 7]
  layout: {face: front, x: 0.72, y: 0.02, w: 0.16, h: 0.16}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 5}
  states:
    type: continuous
    quantity: time
    unit: min
    initial: time_0
    nodes:
    - {id: time_0, label: 0min, value: 0, angle: 0}
    - {id: time_1, label: 10min, value: 10, angle: 30}
    - {id: time_2, label: 20min, value: 20, angle: 60}
    - {id: time_3, label: 30min, value: 30, angle: 90}
    - {id: time_4, label: 40min, value: 40, angle: 120}
    - {id: time_5, label: 50min, value: 50, angle: 150}
    - {id: time_6, label: 60min, value: 60, angle: 180}
    - {id: time_7, label: 70min, value: 70, angle: 210}
    - {id: time_8, label: 80min, value: 80, angle: 240}
    - {id: time_9, label: 90min, value: 90, angle: 270}
    - {id: time_10, label: 100min, value: 100, angle: 300}
    edges:
    - {from: time_0, to: time_1, action: rotate, direction: clockwise, angle: 30, irreversible: true}
    - {from: time_1, to: time_2, action: rotate, direction: clockwise, angle: 30, irreversible: true}
    - {from: time_2, to: time_3, action: rotate, direction: clockwise, angle: 30, irreversible: true}
    - {from: time_3, to: time_4, action: rotate, direction: clockwise, angle: 30, irreversible: true}
    - {from: time_4, to: time_5, action: rotate, direction: clockwise, angle: 30, irreversible: true}
    - {from: time_5, to: time_6, action: rotate, direction: clockwise, angle: 30, irreversible: true}
    - {from: time_6, to: time_7, action: rotate, direction: clockwise, angle: 30, irreversible: true}
    - {from: time_7, to: time_8, action: rotate, direction: clockwise, angle: 30, irreversible: true}
    - {from: time_8, to: time_9, action: rotate, direction: clockwise, angle: 30, irreversible: true}
    - {from: time_9, to: time_10, action: rotate, direction: clockwise, angle: 30, irreversible: true}
- id: heat
  name: heat selector
  kind: switch
  pages: [4, 5, 7]
  layout: {face: front, x: 0.38, y: 0.06, w: 0.16, h: 0.07}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 5}
  states:
    type: discrete
    initial: normal
    nodes:
    - {id: normal, label: normal}
    - {id: delicate, label: delicate}
    - {id: air, label: air only}
    edges:
    - {from: normal, to: delicate, action: set}
    - {from: normal, to: air, action: set}
    - {from: delicate, to: normal, action: set}
    - {from: delicate, to: air, action: set}
    - {from: air, to: normal, action: set}
    - {from: air, to: delicate, action: set}
- id: anti_crease
  name: anti-crease button
  kind: button
  pages: [4, 5]
  layout: {face: front, x: 0.06, y: 0.05, w: 0.08, h: 0.09}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 5}
  states:
    type: binary
    initial: 'off'
    nodes:
    - {id: 'off', label: 'off'}
    - {id: 'on', label: 'on'}
    edges:
    - {from: 'off', to: 'on', action: press}
    - {from: 'on', to: 'off', action: press}
- id: start_pause
  name: start button
  kind: button
  pages: [4, 6]
  layout: {face: front, x: 0.58, y: 0.05, w: 0.08, h: 0.09}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 6}
  states:
    type: momentary
    edges:
    - action: press
      when:
        status: [idle, paused, finished]
      requires:
        door: closed
        timer: {not: time_0}
      message: close the door and turn the timer to a drying time first
      effects:
        set: {status: running}
- id: lint_filter
  name: lint filter
  kind: other
  pages: [4, 6]
  layout: {face: inside, x: 0.38, y: 0.74, w: 0.24, h: 0.12, behind: door}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 6}
  states:
    type: binary
    initial: in
    nodes:
    - {id: in, label: in}
    - {id: out, label: out}
    edges:
    - from: in
      to: out
      action: pull
      requires: {door: open}
      message: the filter sits in the door opening; open the door first
    - from: out
      to: in
      action: push
      requires: {door: open}
      message: the filter sits in the door opening; open the door first
variables:
- id: status
  name: status
  type: enum
  values: [idle, running, paused, finished]
  initial: idle
  provenance: {status: verified, by: mage-library}
logic:
  rules:
  - id: door_open_pauses
    when: {door: open, status: running}
    set: {status: paused}
    provenance: {status: verified, by: mage-library}
  - id: door_open_ends_finished
    when: {door: open, status: finished}
    set: {status: idle}
    provenance: {status: verified, by: mage-library}
  program:
    status: status
    duration: {part: timer}
    on_finish:
      set: {status: finished, timer: time_0}
objects:
- id: towels
  name: wet towels
  initial: basket
  locations: [basket, drum]
locations:
- {id: basket, name: washing basket}
- id: drum
  name: drum
  access: {door: open}
  inside: true
appearance:
  shape: box
  size: [0.598, 0.629, 0.841]
  color: '#f5f5f3'
  panel: top
