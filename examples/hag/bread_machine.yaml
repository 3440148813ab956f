schema_version: 2
id: bread_machine_00012
category: bread_machine
split: train
instance:
  seed: 0
  index: 12
  generator: mage-library 0.1.0
  style: lcd_keys
  display_name: bread machine
  specs: {Rated power: 850 W, Rated voltage: 230 V ~ 50 Hz, Maximum loaf weight: 2.0 lb, Keep warm: 60 min after
      baking, Number of programmes: '10'}
document: {id: manual_bread_machine_00012, brand: Verano, model: VE-848P, language: en, source: 'mage-library 0.1.0
    (seed 0, index 12)', file: manual.pdf, page_count: 16}
pages:
- number: 1
  type: cover
  title: Instruction manual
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
  title: Important safety instructions
  file: pages/page-03.png
  text_file: pages/page-03.txt
  provenance: {page: 3, status: verified, by: mage-library}
- number: 4
  type: safety
  title: For your safety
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
  title: Parts and features
  file: pages/page-06.png
  text_file: pages/page-06.txt
  provenance: {page: 6, status: verified, by: mage-library}
- number: 7
  type: operating_instructions
  title: Operation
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
  type: operating_instructions
  title: Using your appliance
  file: pages/page-09.png
  text_file: pages/page-09.txt
  provenance: {page: 9, status: verified, by: mage-library}
- number: 10
  type: operating_instructions
  title: How to use
  file: pages/page-10.png
  text_file: pages/page-10.txt
  provenance: {page: 10, status: verified, by: mage-library}
- number: 11
  type: programs_settings
  title: Programs and settings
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
  type: cleaning_maintenance
  title: Maintenance
  file: pages/page-13.png
  text_file: pages/page-13.txt
  provenance: {page: 13, status: verified, by: mage-library}
- number: 14
  type: troubleshooting
  title: Problems and solutions
  file: pages/page-14.png
  text_file: pages/page-14.txt
  provenance: {page: 14, status: verified, by: mage-library}
- number: 15
  type: troubleshooting
  title: Fault finding
  file: pages/page-15.png
  text_file: pages/page-15.txt
  provenance: {page: 15, status: verified, by: mage-library}
- number: 16
  type: specifications
  title: Technical specifications
  file: pages/page-16.png
  text_file: pages/page-16.txt
  provenance: {page: 16, status: verified, by: mage-library}
parts:
- id: lid
  name: viewing window lid
  kind: lid
  pages: [6, 7]
  layout: {face: top, x: 0.06, y: 0.04, w: 0.88, h: 0.6}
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
- id: menu
  name: select button
  kind: button
  pages: [6, 7, 11]
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 7}
  states:
    type: discrete
    initial: basic
    nodes:
    - {id: basic, label: Basic, value: 180.0}
    - {id: french, label: French, value: 230.0}
    - {id: wholewheat, label: Wholewheat, value: 220.0}
    - {id: quick, label: Quick, value: 115.0}
    - {id: sweet, label: Sweet, value: 175.0}
    - {id: gluten_free, label: Gluten Free, value: 160.0}
    - {id: cake, label: Cake, value: 90.0}
    - {id: dough, label: Dough, value: 90.0}
    - {id: jam, label: Jam, value: 80.0}
    - {id: bake, label: Bake Only, value: 60.0}
    edges:
    - from: basic
      to: french
      action: press
      requires: {status: idle}
      message: settings cannot be changed while a programme runs; hold Start/Stop to cancel it first
    - from: french
      to: wholewheat
      action: press
      requires: {status: idle}
      message: settings cannot be changed while a programme runs; hold Start/Stop to cancel it first
    - from: wholewheat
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
      to: cake
      action: press
      requires: {status: idle}
      message: settings cannot be changed while a programme runs; hold Start/Stop to cancel it first
    - from: cake
      to: dough
      action: press
      requires: {status: idle}
      message: settings cannot be changed while a programme runs; hold Start/Stop to cancel it first
    - from: dough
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
  layout: {face: top, x: 0.0833, y: 0.78, w: 0.1, h: 0.07}
- id: crust
  name: crust colour button
  kind: button
  pages: [6, 8, 11]
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 8}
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
          not: &id001 [dough, jam]
      message: the crust colour is set before the start and is not offered for Dough or Jam
    - from: medium
      to: dark
      action: press
      requires:
        status: idle
        menu:
          not: *id001
      message: the crust colour is set before the start and is not offered for Dough or Jam
    - from: dark
      to: light
      action: press
      requires:
        status: idle
        menu:
          not: *id001
      message: the crust colour is set before the start and is not offered for Dough or Jam
  layout: {face: top, x: 0.23, y: 0.78, w: 0.1, h: 0.07}
- id: loaf_size
  name: weight key
  kind: button
  pages: [6, 8, 11]
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 8}
  states:
    type: discrete
    initial: lb2
    nodes:
    - {id: lb1_5, label: 1.5 lb}
    - {id: lb2, label: 2.0 lb}
    edges:
    - from: lb1_5
      to: lb2
      action: press
      requires: {status: idle}
      message: settings cannot be changed while a programme runs; hold Start/Stop to cancel it first
    - from: lb2
      to: lb1_5
      action: press
      requires: {status: idle}
      message: settings cannot be changed while a programme runs; hold Start/Stop to cancel it first
  layout: {face: top, x: 0.3767, y: 0.78, w: 0.1, h: 0.07}
- id: timer_down
  name: timer down button
  kind: button
  pages: [6, 9]
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 9}
  states:
    type: momentary
    edges:
    - action: press
      requires: {status: idle}
      effects: {dec: delay}
      message: settings cannot be changed while a programme runs; hold Start/Stop to cancel it first
    max_presses: 3
  layout: {face: top, x: 0.5233, y: 0.78, w: 0.1, h: 0.07}
- id: timer_up
  name: timer up button
  kind: button
  pages: [6, 9]
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 9}
  states:
    type: momentary
    edges:
    - action: press
      requires: {status: idle}
      effects: {inc: delay}
      message: settings cannot be changed while a programme runs; hold Start/Stop to cancel it first
    max_presses: 3
  layout: {face: top, x: 0.67, y: 0.78, w: 0.1, h: 0.07}
- id: start_stop
  name: start/cancel button
  kind: button
  pages: [6, 10]
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 10}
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
  layout: {face: top, x: 0.8167, y: 0.78, w: 0.1, h: 0.07}
- id: display
  name: LCD panel
  kind: display
  pages: [6, 10]
  layout: {face: top, x: 0.3, y: 0.655, w: 0.4, h: 0.09}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 10}
  shows: [menu, crust, loaf_size, delay, status]
  states: {type: display}
variables:
- id: status
  name: status
  type: enum
  values: [idle, running, finished]
  initial: idle
  provenance: {status: verified, by: mage-library}
- id: delay
  name: timer delay
  type: duration
  min: 0s
  max: 13h
  step: 10min
  at_end: clamp
  initial: 0s
  format: hmm
  provenance: {status: verified, by: mage-library}
logic:
  program:
    status: status
    duration: {part: menu}
    on_finish:
      set: {status: finished, delay: 0s}
objects:
- id: bread_pan
  name: baking pan
  initial: counter
  locations: [counter, chamber]
locations:
- {id: counter, name: worktop}
- id: chamber
  name: baking chamber
  access:
    lid: open
    status: [idle, finished]
  inside: true
appearance:
  shape: box
  size: [0.281, 0.379, 0.339]
  color: '#ffffff'
  panel: top
