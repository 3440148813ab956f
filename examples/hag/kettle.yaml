schema_version: 1
id: kettle_00012
category: kettle
split: train
instance:
  seed: 0
  index: 12
  generator: mage-library 0.1.0
  style: lever
  display_name: electric kettle
  specs: {Capacity: 1.7 L, Minimum fill: 0.3 L, Rated power: 3000 W, Rated voltage: 230 V ~ 50 Hz, Cord length: 0.8
      m, Body: glass}
document: {id: manual_kettle_00012, brand: Zentek, model: ZE-689L, language: en, source: 'mage-library 0.1.0 (seed
    0, index 12)', file: manual.pdf, page_count: 14}
pages:
- number: 1
  type: cover
  title: Operating instructions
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
  title: Installation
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
  title: Operating instructions
  file: pages/page-07.png
  text_file: pages/page-07.txt
  provenance: {page: 7, status: verified, by: mage-library}
- number: 8
  type: programs_settings
  title: Programme chart
  file: pages/page-08.png
  text_file: pages/page-08.txt
  provenance: {page: 8, status: verified, by: mage-library}
- number: 9
  type: programs_settings
  title: Settings table
  file: pages/page-09.png
  text_file: pages/page-09.txt
  provenance: {page: 9, status: verified, by: mage-library}
- number: 10
  type: cleaning_maintenance
  title: Cleaning
  file: pages/page-10.png
  text_file: pages/page-10.txt
  provenance: {page: 10, status: verified, by: mage-library}
- number: 11
  type: cleaning_maintenance
  title: Cleaning and care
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
  title: Troubleshooting
  file: pages/page-13.png
  text_file: pages/page-13.txt
  provenance: {page: 13, status: verified, by: mage-library}
- number: 14
  type: specifications
  title: Product data
  file: pages/page-14.png
  text_file: pages/page-14.txt
  provenance: {page: 14, status: verified, by: mage-library}
parts:
- id: lid
  name: hinged lid
  kind: lid
  pages: [6, 7, 8]
  layout: {face: top, x: 0.2, y: 0.15, w: 0.6, h: 0.55}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 7}
  states:
    type: discrete
    initial: closed
    nodes:
    - {id: closed, label: closed}
    - {id: open, label: open}
    edges:
    - {from: open, to: closed, action: close}
- id: lid_button
  name: lid open button
  kind: button
  pages: [6, 7]
  layout: {face: top, x: 0.4, y: 0.78, w: 0.2, h: 0.12}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 7}
  states:
    type: momentary
    edges:
    - action: press
      when: {lid: closed}
      effects:
        set: {lid: open}
- id: kettle
  name: jug
  kind: other
  pages: [6, 7]
  layout: {face: front, x: 0.12, y: 0.04, w: 0.76, h: 0.72}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 7}
  states:
    type: binary
    initial: on_base
    nodes:
    - {id: on_base, label: on base}
    - {id: lifted, label: lifted off base}
    edges:
    - {from: on_base, to: lifted, action: lift}
    - {from: lifted, to: on_base, action: lower}
- id: switch
  name: switch lever
  kind: lever
  pages: [6, 7]
  layout: {face: side, x: 0.78, y: 0.72, w: 0.12, h: 0.1}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 7}
  states:
    type: binary
    initial: 'off'
    nodes:
    - {id: 'off', label: 'off'}
    - {id: 'on', label: 'on'}
    edges:
    - from: 'off'
      to: 'on'
      action: push
      requires: {kettle: on_base}
      message: set the kettle on its power base first
    - {from: 'on', to: 'off', action: pull}
variables:
- id: status
  name: status
  type: enum
  values: [idle, running, finished]
  initial: idle
  provenance: {status: verified, by: mage-library}
logic:
  rules:
  - id: lifting_switches_off
    when: {kettle: lifted, switch: 'on'}
    set: {switch: 'off'}
    provenance: {status: verified, by: mage-library}
  - id: switch_off_stops
    when: {switch: 'off', status: running}
    set: {status: idle}
    provenance: {status: verified, by: mage-library}
  - id: lifted_clears_boiled
    when: {kettle: lifted, status: finished}
    set: {status: idle}
    provenance: {status: verified, by: mage-library}
  - id: switch_on_heats
    when:
      switch: 'on'
      status: [idle, finished]
    set: {status: running}
    provenance: {status: verified, by: mage-library}
  program:
    status: status
    duration: {value: 3min}
    on_finish:
      set: {status: finished, switch: 'off'}
objects:
- id: filter
  name: spout filter
  initial: spout
  locations: [spout, sink]
locations:
- id: spout
  name: spout
  access: {lid: open}
  inside: true
- {id: sink, name: kitchen sink}
appearance:
  shape: cylinder
  size: [0.222, 0.188, 0.254]
  color: '#b22222'
  panel: side
