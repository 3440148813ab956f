schema_version: 1
id: rice_cooker_00012
category: rice_cooker
split: train
instance:
  seed: 0
  index: 12
  generator: mage-library 0.1.0
  style: micom
  display_name: rice cooker
  specs: {Rated power: 860 W, Rated voltage: 120 V ~ 60 Hz, Capacity: 10 cups uncooked rice / 1.8 L, Keep warm power: 50
      W, Cord: retractable}
document: {id: manual_rice_cooker_00012, brand: Nordvik, model: NO-317C, language: en, source: 'mage-library 0.1.0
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
  title: Operation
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
  title: Cooking guide
  file: pages/page-09.png
  text_file: pages/page-09.txt
  provenance: {page: 9, status: verified, by: mage-library}
- number: 10
  type: cleaning_maintenance
  title: Cleaning and care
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
  type: troubleshooting
  title: Before calling for service
  file: pages/page-13.png
  text_file: pages/page-13.txt
  provenance: {page: 13, status: verified, by: mage-library}
- number: 14
  type: specifications
  title: Technical data
  file: pages/page-14.png
  text_file: pages/page-14.txt
  provenance: {page: 14, status: verified, by: mage-library}
parts:
- id: lid
  name: cooker lid
  kind: lid
  pages: [5, 6]
  layout: {face: top, x: 0.08, y: 0.05, w: 0.84, h: 0.62}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 6}
  states:
    type: binary
    initial: closed
    nodes:
    - {id: closed, label: closed}
    - {id: open, label: open}
    edges:
    - {from: open, to: closed, action: close, irreversible: true}
- id: lid_release
  name: lid open button
  kind: button
  pages: [5, 6]
  layout: {face: front, x: 0.4, y: 0.08, w: 0.2, h: 0.08}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 6}
  states:
    type: momentary
    edges:
    - action: press
      when: {lid: closed}
      effects:
        set: {lid: open}
- id: display
  name: digital display
  kind: display
  pages: [5, 6]
  layout: {face: front, x: 0.3, y: 0.3, w: 0.4, h: 0.18}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 6}
  shows: [menu, delay, status]
  states: {type: display}
- id: menu
  name: menu key
  kind: button
  pages: [5, 6, 8]
  layout: {face: front, x: 0.12, y: 0.6, w: 0.16, h: 0.08}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 6}
  states:
    type: discrete
    initial: white
    nodes:
    - {id: white, label: white rice, value: 50}
    - {id: mixed, label: mixed rice, value: 55}
    - {id: brown, label: brown rice, value: 100}
    - {id: porridge, label: porridge, value: 90}
    - {id: steam, label: steam, value: 30}
    - {id: jasmine, label: jasmine rice, value: 45}
    edges:
    - from: white
      to: mixed
      action: press
      requires:
        status: &id001 [idle, finished, keep_warm]
    - from: mixed
      to: brown
      action: press
      requires:
        status: *id001
    - from: brown
      to: porridge
      action: press
      requires:
        status: *id001
    - from: porridge
      to: steam
      action: press
      requires:
        status: *id001
    - from: steam
      to: jasmine
      action: press
      requires:
        status: *id001
    - from: jasmine
      to: white
      action: press
      requires:
        status: *id001
    unit: min
    quantity: cooking time
- id: delay
  name: delay timer key
  kind: button
  pages: [5, 7, 8]
  layout: {face: front, x: 0.32, y: 0.6, w: 0.16, h: 0.08}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 7}
  states:
    type: discrete
    initial: 'off'
    nodes:
    - {id: 'off', label: no delay, display: ''}
    - {id: h6, label: ready in 6h, display: +6H}
    - {id: h8, label: ready in 8h, display: +8H}
    - {id: h10, label: ready in 10h, display: +10H}
    - {id: h13, label: ready in 13h, display: +13H}
    edges:
    - from: 'off'
      to: h6
      action: press
      requires:
        status: &id002 [idle, finished, keep_warm]
    - from: h6
      to: h8
      action: press
      requires:
        status: *id002
    - from: h8
      to: h10
      action: press
      requires:
        status: *id002
    - from: h10
      to: h13
      action: press
      requires:
        status: *id002
    - from: h13
      to: 'off'
      action: press
      requires:
        status: *id002
- id: cook
  name: start button
  kind: button
  pages: [5, 7]
  layout: {face: front, x: 0.56, y: 0.6, w: 0.16, h: 0.08}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 7}
  states:
    type: momentary
    edges:
    - action: press
      when:
        status: [idle, finished, keep_warm]
        delay: 'off'
      requires: &id003 {lid: closed, inner_pot: cooker}
      message: seat the inner pot and close the lid first
      effects:
        set: {status: running}
    - action: press
      when:
        status: [idle, finished, keep_warm]
      requires: *id003
      message: seat the inner pot and close the lid first
      effects:
        set: {status: scheduled}
- id: warm_cancel
  name: keep warm/cancel button
  kind: button
  pages: [5, 7]
  layout: {face: front, x: 0.76, y: 0.6, w: 0.16, h: 0.08}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 7}
  states:
    type: momentary
    edges:
    - action: press
      when:
        status: [running, finished, keep_warm, scheduled]
      effects:
        set: {status: idle}
    - action: press
      when: {status: idle}
      effects:
        set: {status: keep_warm}
    max_presses: 2
variables:
- id: status
  name: status
  type: enum
  values: [idle, scheduled, running, finished, keep_warm]
  initial: idle
  provenance: {status: verified, by: mage-library}
  display: {running: COOK, keep_warm: WARM, finished: DONE, scheduled: TIMER}
logic:
  rules:
  - id: pot_removed_stops
    when:
      inner_pot: {not: cooker}
      status: [running, scheduled, keep_warm, finished]
    set: {status: idle}
    provenance: {status: verified, by: mage-library}
  program:
    status: status
    duration: {part: menu}
    on_finish:
      set: {status: finished}
objects:
- id: inner_pot
  name: inner cooking pan
  initial: cooker
  locations: [counter, cooker]
locations:
- {id: counter, name: counter}
- id: cooker
  name: inner housing
  access: {lid: open}
  inside: true
appearance:
  shape: cylinder
  size: [0.31, 0.36, 0.272]
  color: '#2a2a2a'
  panel: front
