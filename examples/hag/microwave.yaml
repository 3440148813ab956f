schema_version: 1
id: microwave_00012
category: microwave
split: train
instance:
  seed: 0
  index: 12
  generator: mage-library 0.1.0
  style: mechanical
  display_name: microwave oven
  specs: {Rated microwave power output: 1100 W, Rated voltage: 230 V ~ 50 Hz, Oven capacity: 17 L, Turntable diameter: 270
      mm}
document: {id: manual_microwave_00012, brand: Quintra, model: QU-385H, language: en, source: 'mage-library 0.1.0
    (seed 0, index 12)', file: manual.pdf, page_count: 11}
pages:
- number: 1
  type: cover
  title: Operating instructions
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
  title: Installation
  file: pages/page-03.png
  text_file: pages/page-03.txt
  provenance: {page: 3, status: verified, by: mage-library}
- number: 4
  type: product_overview
  title: Product diagram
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
  title: Operating instructions
  file: pages/page-06.png
  text_file: pages/page-06.txt
  provenance: {page: 6, status: verified, by: mage-library}
- number: 7
  type: programs_settings
  title: Programs and settings
  file: pages/page-07.png
  text_file: pages/page-07.txt
  provenance: {page: 7, status: verified, by: mage-library}
- number: 8
  type: cleaning_maintenance
  title: Cleaning
  file: pages/page-08.png
  text_file: pages/page-08.txt
  provenance: {page: 8, status: verified, by: mage-library}
- number: 9
  type: cleaning_maintenance
  title: Cleaning
  file: pages/page-09.png
  text_file: pages/page-09.txt
  provenance: {page: 9, status: verified, by: mage-library}
- number: 10
  type: troubleshooting
  title: Fault finding
  file: pages/page-10.png
  text_file: pages/page-10.txt
  provenance: {page: 10, status: verified, by: mage-library}
- number: 11
  type: specifications
  title: Technical data
  file: pages/page-11.png
  text_file: pages/page-11.txt
  provenance: {page: 11, status: verified, by: mage-library}
parts:
- id: door
  name: microwave door
  aliases: [door]
  kind: door
  pages: [4, 5]
  layout: {face: front, x: 0.04, y: 0.08, w: 0.62, h: 0.84}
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
    - {from: open, to: closed, action: close}
- id: power_knob
  name: power knob
  kind: dial
  pages: [4, 5, 7]
  layout: {face: front, x: 0.76, y: 0.2, w: 0.14, h: 0.14}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 5}
  states:
    type: discrete
    initial: low
    nodes:
    - {id: low, label: Low, angle: 0}
    - {id: defrost, label: Defrost, angle: 45}
    - {id: med, label: Med, angle: 90}
    - {id: med_high, label: MedHigh, angle: 135}
    - {id: high, label: High, angle: 180}
    edges:
    - {from: low, to: defrost, action: rotate, direction: clockwise, angle: 45}
    - {from: defrost, to: low, action: rotate, direction: counterclockwise, angle: 45}
    - {from: defrost, to: med, action: rotate, direction: clockwise, angle: 45}
    - {from: med, to: defrost, action: rotate, direction: counterclockwise, angle: 45}
    - {from: med, to: med_high, action: rotate, direction: clockwise, angle: 45}
    - {from: med_high, to: med, action: rotate, direction: counterclockwise, angle: 45}
    - {from: med_high, to: high, action: rotate, direction: clockwise, angle: 45}
    - {from: high, to: med_high, action: rotate, direction: counterclockwise, angle: 45}
- id: timer
  name: timer knob
  kind: knob
  pages: [4, 6, 7]
  layout: {face: front, x: 0.76, y: 0.55, w: 0.14, h: 0.14}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 6}
  states:
    type: continuous
    quantity: time
    unit: min
    initial: time_0
    nodes:
    - {id: time_0, label: 0min, value: 0, angle: 0}
    - {id: time_1, label: 2min, value: 2, angle: 24}
    - {id: time_2, label: 4min, value: 4, angle: 48}
    - {id: time_3, label: 6min, value: 6, angle: 72}
    - {id: time_4, label: 8min, value: 8, angle: 96}
    - {id: time_5, label: 10min, value: 10, angle: 120}
    edges:
    - {from: time_0, to: time_1, action: rotate, direction: clockwise, angle: 24}
    - {from: time_1, to: time_0, action: rotate, direction: counterclockwise, angle: 24}
    - {from: time_1, to: time_2, action: rotate, direction: clockwise, angle: 24}
    - {from: time_2, to: time_1, action: rotate, direction: counterclockwise, angle: 24}
    - {from: time_2, to: time_3, action: rotate, direction: clockwise, angle: 24}
    - {from: time_3, to: time_2, action: rotate, direction: counterclockwise, angle: 24}
    - {from: time_3, to: time_4, action: rotate, direction: clockwise, angle: 24}
    - {from: time_4, to: time_3, action: rotate, direction: counterclockwise, angle: 24}
    - {from: time_4, to: time_5, action: rotate, direction: clockwise, angle: 24}
    - {from: time_5, to: time_4, action: rotate, direction: counterclockwise, angle: 24}
variables:
- id: status
  name: status
  type: enum
  values: [idle, running, paused, finished]
  initial: idle
  provenance: {status: verified, by: mage-library}
logic:
  rules:
  - id: timer_starts_cooking
    when:
      timer: {not: time_0}
      door: closed
      status: [idle, finished, paused]
    set: {status: running}
    provenance: {status: verified, by: mage-library}
  - id: door_pauses_cooking
    when: {door: open, status: running}
    set: {status: paused}
    provenance: {status: verified, by: mage-library}
  - id: timer_at_zero_stops
    when:
      timer: time_0
      status: [running, paused]
    set: {status: idle}
    provenance: {status: verified, by: mage-library}
  program:
    status: status
    duration: {part: timer}
    on_finish:
      set: {timer: time_0}
objects:
- id: soup
  name: bowl of soup
  initial: counter
  locations: [counter, turntable]
locations:
- {id: counter, name: counter}
- id: turntable
  name: turntable
  access: {door: open}
  inside: true
appearance:
  shape: box
  size: [0.459, 0.284, 0.381]
  color: '#f4f4f0'
  panel: right
