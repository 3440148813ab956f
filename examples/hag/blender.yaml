schema_version: 1
id: blender_00012
category: blender
split: train
instance:
  seed: 0
  index: 12
  generator: mage-library 0.1.0
  style: program_dial
  display_name: blender
  specs: {Rated power: 1500 W, Jar capacity: 1.75 L, Rated voltage: 230 V ~ 50 Hz, Jar material: BPA-free plastic,
    Maximum continuous operation: 1 min}
document: {id: manual_blender_00012, brand: Aurelle, model: AU-631D, language: en, source: 'mage-library 0.1.0 (seed
    0, index 12)', file: manual.pdf, page_count: 13}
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
  title: Setting up your appliance
  file: pages/page-04.png
  text_file: pages/page-04.txt
  provenance: {page: 4, status: verified, by: mage-library}
- number: 5
  type: product_overview
  title: Product overview
  file: pages/page-05.png
  text_file: pages/page-05.txt
  provenance: {page: 5, status: verified, by: mage-library}
- number: 6
  type: operating_instructions
  title: Operation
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
  title: Operating instructions
  file: pages/page-08.png
  text_file: pages/page-08.txt
  provenance: {page: 8, status: verified, by: mage-library}
- number: 9
  type: programs_settings
  title: Programs and settings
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
  type: cleaning_maintenance
  title: Care and cleaning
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
  type: specifications
  title: Specifications
  file: pages/page-13.png
  text_file: pages/page-13.txt
  provenance: {page: 13, status: verified, by: mage-library}
parts:
- id: jar
  name: glass jar
  kind: other
  pages: [5, 6]
  layout: {face: front, x: 0.2, y: 0.08, w: 0.6, h: 0.62}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 6}
  states:
    type: binary
    initial: seated
    nodes:
    - {id: seated, label: locked on base}
    - {id: lifted, label: lifted off}
    edges:
    - {from: seated, to: lifted, action: lift}
    - {from: lifted, to: seated, action: lower}
- id: lid
  name: lid
  kind: lid
  pages: [5, 6]
  layout: {face: top, x: 0.25, y: 0.25, w: 0.5, h: 0.5}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 6}
  states:
    type: binary
    initial: fitted
    nodes:
    - {id: fitted, label: fitted}
    - {id: removed, label: removed}
    edges:
    - {from: fitted, to: removed, action: lift}
    - {from: removed, to: fitted, action: lower}
- id: display
  name: display
  kind: display
  pages: [5, 7]
  layout: {face: front, x: 0.3, y: 0.715, w: 0.4, h: 0.075}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 7}
  shows: [program, status]
  states: {type: display}
- id: program
  name: program dial
  kind: dial
  pages: [5, 7, 9]
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 7}
  states:
    type: discrete
    initial: ice_crush
    nodes:
    - {id: ice_crush, label: Crush, angle: 0, value: 30.0}
    - {id: soup, label: Hot Soup, angle: 45, value: 360.0}
    - {id: dips, label: Dips & Spreads, angle: 90, value: 60.0}
    edges:
    - from: ice_crush
      to: soup
      action: rotate
      direction: clockwise
      angle: 45
      requires:
        status: &id001 [idle, finished]
      message: stop the blender before choosing another program
    - from: soup
      to: ice_crush
      action: rotate
      direction: counterclockwise
      angle: 45
      requires:
        status: *id001
      message: stop the blender before choosing another program
    - from: soup
      to: dips
      action: rotate
      direction: clockwise
      angle: 45
      requires:
        status: *id001
      message: stop the blender before choosing another program
    - from: dips
      to: soup
      action: rotate
      direction: counterclockwise
      angle: 45
      requires:
        status: *id001
      message: stop the blender before choosing another program
    unit: s
  layout: {face: front, x: 0.1533, y: 0.8, w: 0.16, h: 0.12}
- id: start
  name: start key
  kind: button
  pages: [5, 8]
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 8}
  states:
    type: momentary
    edges:
    - action: press
      when: {status: running}
      effects:
        set: {status: idle}
    - action: press
      when:
        status: [idle, finished]
      requires: {jar: seated, lid: fitted}
      message: the motor only runs with the jar locked on the base and the lid on
      effects:
        set: {status: running}
  layout: {face: front, x: 0.445, y: 0.8, w: 0.11, h: 0.08}
- id: pulse
  name: pulse key
  kind: button
  pages: [5, 8]
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 8}
  states:
    type: momentary
    edges:
    - action: hold
      duration: 2s
      requires:
        jar: seated
        lid: fitted
        status: [idle, finished]
      message: the motor only runs with the jar locked on the base and the lid on
  layout: {face: front, x: 0.7117, y: 0.8, w: 0.11, h: 0.08}
variables:
- id: status
  name: status
  type: enum
  values: [idle, running, finished]
  initial: idle
  provenance: {status: verified, by: mage-library}
logic:
  rules:
  - id: jar_lifted_stops
    when: {jar: lifted, status: running}
    set: {status: idle}
    provenance: {status: verified, by: mage-library}
  - id: lid_off_stops
    when: {lid: removed, status: running}
    set: {status: idle}
    provenance: {status: verified, by: mage-library}
  - id: lid_off_after_program
    when: {lid: removed, status: finished}
    set: {status: idle}
    provenance: {status: verified, by: mage-library}
  program:
    status: status
    duration: {part: program}
    on_finish:
      set: {status: finished}
objects:
- id: fruit
  name: banana slices
  initial: counter
  locations: [counter, jar]
locations:
- {id: counter, name: worktop}
- id: jar
  name: jar opening
  access: {lid: removed}
  inside: true
appearance:
  shape: box
  size: [0.203, 0.179, 0.5]
  color: '#222222'
  panel: front
