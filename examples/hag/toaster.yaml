schema_version: 1
id: toaster_00012
category: toaster
split: train
instance:
  seed: 0
  index: 12
  generator: mage-library 0.1.0
  style: digital
  display_name: toaster
  specs: {Rated power: 800 W, Rated voltage: 220-240 V ~ 50/60 Hz, Number of slots: '2', Slot width: 38 mm, Cord length: 1.0
      m, Net weight: 2.4 kg}
document: {id: manual_toaster_00012, brand: Castell, model: CA-781H, language: en, source: 'mage-library 0.1.0 (seed
    0, index 12)', file: manual.pdf, page_count: 14}
pages:
- number: 1
  type: cover
  title: User manual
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
  title: Setting up your appliance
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
  title: Product diagram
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
  type: operating_instructions
  title: Using your appliance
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
  title: Operating instructions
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
  title: Fault finding
  file: pages/page-13.png
  text_file: pages/page-13.txt
  provenance: {page: 13, status: verified, by: mage-library}
- number: 14
  type: specifications
  title: Specifications
  file: pages/page-14.png
  text_file: pages/page-14.txt
  provenance: {page: 14, status: verified, by: mage-library}
parts:
- id: lever
  name: carriage lever
  kind: lever
  pages: [5, 6]
  layout: {face: side, x: 0.72, y: 0.12, w: 0.16, h: 0.1}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 6}
  states:
    type: binary
    initial: up
    nodes:
    - {id: up, label: raised}
    - {id: down, label: lowered}
    edges:
    - {from: up, to: down, action: push}
    - from: down
      to: up
      action: lift
      effects:
        set: {status: idle}
      requires:
        status: {not: running}
      message: the carriage is held down electronically; press Cancel to raise it
- id: display
  name: shade display
  kind: display
  pages: [5, 6]
  layout: {face: side, x: 0.12, y: 0.55, w: 0.32, h: 0.12}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 6}
  shows: [shade, status, bagel, defrost]
  states: {type: display}
- id: lighter
  name: lighter button
  kind: button
  pages: [5, 7]
  layout: {face: side, x: 0.12, y: 0.42, w: 0.14, h: 0.08}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 7}
  states:
    type: momentary
    edges:
    - action: press
      when: {shade: s2}
      effects:
        set: {shade: s1}
    - action: press
      when: {shade: s3}
      effects:
        set: {shade: s2}
    - action: press
      when: {shade: s4}
      effects:
        set: {shade: s3}
    - action: press
      when: {shade: s5}
      effects:
        set: {shade: s4}
    max_presses: 4
- id: darker
  name: darker button
  kind: button
  pages: [5, 7]
  layout: {face: side, x: 0.3, y: 0.42, w: 0.14, h: 0.08}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 7}
  states:
    type: momentary
    edges:
    - action: press
      when: {shade: s1}
      effects:
        set: {shade: s2}
    - action: press
      when: {shade: s2}
      effects:
        set: {shade: s3}
    - action: press
      when: {shade: s3}
      effects:
        set: {shade: s4}
    - action: press
      when: {shade: s4}
      effects:
        set: {shade: s5}
    max_presses: 4
- id: cancel
  name: stop button
  kind: button
  pages: [5, 8]
  layout: {face: side, x: 0.12, y: 0.2, w: 0.32, h: 0.1}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 8}
  states:
    type: momentary
    edges:
    - action: press
      when: {status: running}
      effects:
        set: {status: idle, lever: up, bagel: 'off', defrost: 'off'}
- id: bagel
  name: bagel function button
  kind: button
  pages: [5, 8]
  layout: {face: side, x: 0.55, y: 0.3, w: 0.14, h: 0.08}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 8}
  states:
    type: binary
    initial: 'off'
    nodes:
    - {id: 'off', label: bagel light off, display: ''}
    - {id: 'on', label: bagel light on, display: BAGEL}
    edges:
    - {from: 'off', to: 'on', action: press}
    - {from: 'on', to: 'off', action: press}
- id: defrost
  name: frozen button
  kind: button
  pages: [5, 9]
  layout: {face: side, x: 0.55, y: 0.42, w: 0.14, h: 0.08}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 9}
  states:
    type: binary
    initial: 'off'
    nodes:
    - {id: 'off', label: defrost light off, display: ''}
    - {id: 'on', label: defrost light on, display: DEFROST}
    edges:
    - {from: 'off', to: 'on', action: press}
    - {from: 'on', to: 'off', action: press}
- id: crumb_tray
  name: crumb drawer
  kind: tray
  pages: [5, 9]
  layout: {face: front, x: 0.2, y: 0.9, w: 0.6, h: 0.07}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 9}
  states:
    type: binary
    initial: in
    nodes:
    - {id: in, label: pushed in}
    - {id: out, label: pulled out}
    edges:
    - {from: in, to: out, action: pull}
    - {from: out, to: in, action: push}
variables:
- id: status
  name: status
  type: enum
  values: [idle, running, finished]
  initial: idle
  provenance: {status: verified, by: mage-library}
- id: shade
  name: shade setting
  type: enum
  values: [s1, s2, s3, s4, s5]
  initial: s4
  provenance: {status: verified, by: mage-library}
  display: {s1: '1', s2: '2', s3: '3', s4: '4', s5: '5'}
logic:
  rules:
  - id: lever_down_starts_toasting
    when:
      lever: down
      status: [idle, finished]
    set: {status: running}
    provenance: {status: verified, by: mage-library}
  interlocks:
  - id: shade_locked_while_toasting
    when: {status: running}
    blocks:
      parts: [lighter, darker]
    message: the shade cannot be changed once toasting has started
    provenance: {status: verified, by: mage-library}
  program:
    status: status
    duration: {value: 3min}
    on_finish:
      set: {status: finished, lever: up, bagel: 'off', defrost: 'off'}
objects:
- id: bread
  name: slice of bread
  initial: counter
  locations: [counter, toaster_slot]
locations:
- {id: counter, name: counter}
- id: toaster_slot
  name: toaster slot
  access: {lever: up}
  inside: true
appearance:
  shape: box
  size: [0.277, 0.218, 0.198]
  color: '#2f4f7f'
  panel: front
  slots: 2
