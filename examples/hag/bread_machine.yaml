schema_version: 1
id: bread_machine_00013
category: bread_machine
split: train
instance:
  seed: 0
  index: 13
  generator: mage-library 0.1.0
  style: compact
  display_name: bread machine
  specs: {Rated power: 550 W, Rated voltage: 230 V ~ 50 Hz, Maximum loaf weight: 750 g, Keep warm: 60 min after
      baking, Number of programmes: '6'}
document: {id: manual_bread_machine_00013, brand: Ardent, model: AR-440T, language: en, source: 'mage-library 0.1.0
    (seed 0, index 13)', file: manual.pdf, page_count: 12}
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
  title: Using your appliance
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
  type: programs_settings
  title: Settings table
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
  type: cleaning_maintenance
  title: Care and cleaning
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
  type: troubleshooting
  title: Before calling for service
  file: pages/page-11.png
  text_file: pages/page-11.txt
  provenance: {page: 11, status: verified, by: mage-library}
- number: 12
  type: specifications
  title: Technical specifications
  file: pages/page-12.png
  text_file: pages/page-12.txt
  provenance: {page: 12, status: verified, by: mage-library}
parts:
- id: lid
  name: lid
  kind: lid
  pages: [4, 5]
  layout: {face: top, x: 0.06, y: 0.04, w: 0.88, h: 0.6}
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
- id: menu
  name: menu button
  kind: button
  pages: [4, 5, 7]
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 5}
  states:
    type: discrete
    initial: basic
    nodes:
    - {id: basic, label: Normal, value: 180.0}
    - {id: quick, label: Rapid Bake, value: 115.0}
    - {id: sweet, label: Brioche, value: 175.0}
    - {id: gluten_free, label: Gluten Free, value: 160.0}
    - {id: jam, label: Jam, value: 80.0}
    - {id: bake, label: Bake, value: 60.0}
    edges:
    - from: basic
      to: quick
      action: press
      requires: {status: idle}
      message: settings cannot be changed while a programme runs; hold Start/Stop to cancel it first
    - from: quick
      to: sweet
      action: press
      requires: {status: idle}
      message: settings cannot be changed while a programme runs; hold Start/Stop to cancel it first
    - from: sweet
      to: gluten_free
      action: press
      requires: {status: idle}
      message: settings cannot be changed while a programme runs; hold Start/Stop to cancel it first
    - from: gluten_free
      to: jam
      action: press
      requires: {status: idle}
      message: settings cannot be changed while a programme runs; hold Start/Stop to cancel it first
    - from: jam
      to: bake
      action: press
      requires: {status: idle}
      message: settings cannot be changed while a programme runs; hold Start/Stop to cancel it first
    - from: bake
      to: basic
      action: press
      requires: {status: idle}
      message: settings cannot be changed while a programme runs; hold Start/Stop to cancel it first
    unit: min
  layout: {face: top, x: 0.25, y: 0.78, w: 0.1, h: 0.07}
- id: crust
  name: color key
  kind: button
  pages: [4, 5, 7]
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 5}
  states:
    type: discrete
    initial: medium
    nodes:
    - {id: light, label: light}
    - {id: medium, label: medium}
    - {id: dark, label: dark}
    edges:
    - from: light
      to: medium
      action: press
      requires:
        status: idle
        menu:
          not: &id001 [jam]
      message: the crust colour is set before the start and is not offered for Jam
    - from: medium
      to: dark
      action: press
      requires:
        status: idle
        menu:
          not: *id001
      message: the crust colour is set before the start and is not offered for Jam
    - from: dark
      to: light
      action: press
      requires:
        status: idle
        menu:
          not: *id001
      message: the crust colour is set before the start and is not offered for Jam
  layout: {face: top, x: 0.45, y: 0.78, w: 0.1, h: 0.07}
- id: start_stop
  name: start/stop button
  kind: button
  pages: [4, 5]
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 5}
  states:
    type: momentary
    edges:
    - action: press
      when: {status: idle}
      requires: {bread_pan: chamber}
      message: fit the bread pan into the baking chamber first
      effects:
        set: {status: running}
    - action: hold
      duration: 2s
      when:
        status: [running, finished]
      effects:
        set: {status: idle}
  layout: {face: top, x: 0.65, y: 0.78, w: 0.1, h: 0.07}
- id: display
  name: LCD panel
  kind: display
  pages: [4, 6]
  layout: {face: top, x: 0.3, y: 0.655, w: 0.4, h: 0.09}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 6}
  shows: [menu, crust, status]
  states: {type: display}
variables:
- id: status
  name: status
  type: enum
  values: [idle, running, finished]
  initial: idle
  provenance: {status: verified, by: mage-library}
logic:
  program:
    status: status
    duration: {part: menu}
    on_finish:
      set: {status: finished}
objects:
- id: bread_pan
  name: bread tin
  initial: counter
  locations: [counter, chamber]
locations:
- {id: counter, name: counter}
- id: chamber
  name: pan holder
  access:
    lid: open
    status: [idle, finished]
  inside: true
appearance:
  shape: box
  size: [0.247, 0.398, 0.294]
  color: '#d8d2c4'
  panel: top
