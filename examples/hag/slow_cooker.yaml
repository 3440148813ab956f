schema_version: 1
id: slow_cooker_00012
category: slow_cooker
split: train
instance:
  seed: 0
  index: 12
  generator: mage-library 0.1.0
  style: manual_knob
  display_name: slow cooker
  specs: {Capacity: 5.7 L, Rated power: 291 W, Rated voltage: 220-240 V ~ 50 Hz, Cooking times: 'Low 7-9 h, High
      3-5 h', Crock: 'removable stoneware, oven and dishwasher safe'}
document: {id: manual_slow_cooker_00012, brand: Zentek, model: ZE-862R, language: en, source: 'mage-library 0.1.0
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
  title: Safety warnings
  file: pages/page-03.png
  text_file: pages/page-03.txt
  provenance: {page: 3, status: verified, by: mage-library}
- number: 4
  type: installation
  title: Installation guide
  file: pages/page-04.png
  text_file: pages/page-04.txt
  provenance: {page: 4, status: verified, by: mage-library}
- number: 5
  type: installation
  title: Installation guide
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
  type: programs_settings
  title: Cooking guide
  file: pages/page-08.png
  text_file: pages/page-08.txt
  provenance: {page: 8, status: verified, by: mage-library}
- number: 9
  type: programs_settings
  title: Programme chart
  file: pages/page-09.png
  text_file: pages/page-09.txt
  provenance: {page: 9, status: verified, by: mage-library}
- number: 10
  type: cleaning_maintenance
  title: Maintenance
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
  title: Problems and solutions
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
  type: specifications
  title: Technical specifications
  file: pages/page-14.png
  text_file: pages/page-14.txt
  provenance: {page: 14, status: verified, by: mage-library}
parts:
- id: lid
  name: tempered glass lid
  kind: lid
  pages: [6, 7]
  layout: {face: top, x: 0.1, y: 0.1, w: 0.8, h: 0.8}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 7}
  states:
    type: binary
    initial: down
    nodes:
    - {id: down, label: down}
    - {id: up, label: up}
    edges:
    - {from: down, to: up, action: lift}
    - from: up
      to: down
      action: lower
      requires:
        pork: {not: 'held:crock'}
      message: take your hand out of the pot before lowering the lid
- id: heat_knob
  name: heat setting knob
  kind: dial
  pages: [6, 7, 8]
  layout: {face: front, x: 0.42, y: 0.6, w: 0.16, h: 0.22}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 7}
  states:
    type: discrete
    initial: 'off'
    nodes:
    - {id: 'off', label: 'off', angle: 0}
    - {id: low, label: low, angle: 45}
    - {id: high, label: high, angle: 90}
    - {id: warm, label: warm, angle: 135}
    edges:
    - {from: 'off', to: low, action: rotate, direction: clockwise, angle: 45}
    - {from: low, to: 'off', action: rotate, direction: counterclockwise, angle: 45}
    - {from: low, to: high, action: rotate, direction: clockwise, angle: 45}
    - {from: high, to: low, action: rotate, direction: counterclockwise, angle: 45}
    - {from: high, to: warm, action: rotate, direction: clockwise, angle: 45}
    - {from: warm, to: high, action: rotate, direction: counterclockwise, angle: 45}
variables:
- id: indicator
  name: power indicator light
  type: enum
  values: ['off', 'on']
  initial: 'off'
  provenance: {status: verified, by: mage-library}
logic:
  rules:
  - id: indicator_on
    when:
      heat_knob: {not: 'off'}
      indicator: 'off'
    set: {indicator: 'on'}
    provenance: {status: verified, by: mage-library}
  - id: indicator_off
    when: {heat_knob: 'off', indicator: 'on'}
    set: {indicator: 'off'}
    provenance: {status: verified, by: mage-library}
objects:
- id: pork
  name: pork shoulder
  initial: counter
  locations: [counter, crock]
locations:
- {id: counter, name: counter}
- id: crock
  name: stoneware crock
  access: {lid: up}
  inside: true
appearance:
  shape: oval
  size: [0.391, 0.314, 0.268]
  color: '#1f1f1f'
  panel: front
