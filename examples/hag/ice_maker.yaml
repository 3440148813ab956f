schema_version: 1
id: ice_maker_00012
category: ice_maker
split: train
instance:
  seed: 0
  index: 12
  generator: mage-library 0.1.0
  style: bullet_slider
  display_name: ice maker
  specs: {Ice production: 18 kg per 24 h, Water reservoir capacity: 2.2 L, Rated power: 120 W, Rated voltage: 120
      V ~ 60 Hz, Refrigerant: R290, Ambient temperature: 10-32 °C}
document: {id: manual_ice_maker_00012, brand: Morrow, model: MO-838D, language: en, source: 'mage-library 0.1.0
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
  type: installation
  title: Installation guide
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
  type: product_overview
  title: Know your appliance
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
  type: operating_instructions
  title: Operation
  file: pages/page-07.png
  text_file: pages/page-07.txt
  provenance: {page: 7, status: verified, by: mage-library}
- number: 8
  type: programs_settings
  title: Settings table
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
  type: cleaning_maintenance
  title: Care and cleaning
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
  title: Fault finding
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
- id: power
  name: on/off switch
  kind: switch
  pages: [5, 6]
  layout: {face: side, x: 0.7, y: 0.75, w: 0.12, h: 0.1}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 6}
  states:
    type: binary
    initial: 'off'
    nodes:
    - {id: 'off', label: 'off'}
    - {id: 'on', label: 'on'}
    edges:
    - {from: 'off', to: 'on', action: toggle}
    - from: 'on'
      to: 'off'
      action: toggle
      effects:
        set: {status: idle}
- id: indicators
  name: LED indicator panel
  kind: display
  pages: [5, 6]
  layout: {face: top, x: 0.64, y: 0.06, w: 0.24, h: 0.12}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 6}
  shows: [ice_size, status, add_water_light, ice_full_light]
  lit: {power: 'on'}
  states: {type: display}
- id: ice_size
  name: cube size selector
  kind: slider
  pages: [5, 6, 8]
  layout: {face: top, x: 0.3, y: 0.07, w: 0.3, h: 0.1}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 6}
  states:
    type: discrete
    initial: large
    nodes:
    - {id: small, label: S, value: 7.0}
    - {id: large, label: L, value: 12.0}
    edges:
    - from: small
      to: large
      action: set
      requires:
        status: &id001 [idle, finished]
      message: the size can only be changed between ice-making cycles
    - from: large
      to: small
      action: set
      requires:
        status: *id001
      message: the size can only be changed between ice-making cycles
    unit: min
- id: lid
  name: lid
  kind: lid
  pages: [5, 6]
  layout: {face: top, x: 0.1, y: 0.32, w: 0.8, h: 0.62}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 6}
  states:
    type: binary
    initial: closed
    nodes:
    - {id: closed, label: closed}
    - {id: open, label: open}
    edges:
    - {from: closed, to: open, action: open}
    - {from: open, to: closed, action: close}
- id: ice_basket
  name: ice tray
  kind: tray
  pages: [5, 7]
  layout: {face: top, x: 0.18, y: 0.4, w: 0.64, h: 0.5, behind: lid}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 7}
  states:
    type: binary
    initial: in_place
    nodes:
    - {id: in_place, label: in place}
    - {id: lifted_out, label: lifted out}
    edges:
    - from: in_place
      to: lifted_out
      action: lift
      requires: {lid: open}
      effects:
        set: {ice: empty}
      message: open the lid to reach the ice basket
    - from: lifted_out
      to: in_place
      action: lower
      requires: {lid: open}
      message: open the lid to reach the ice basket
- id: drain_plug
  name: drain cap
  kind: other
  pages: [5, 7]
  layout: {face: front, x: 0.44, y: 0.88, w: 0.12, h: 0.08}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 7}
  states:
    type: binary
    initial: fitted
    nodes:
    - {id: fitted, label: fitted}
    - {id: pulled_out, label: pulled out}
    edges:
    - {from: fitted, to: pulled_out, action: pull}
    - {from: pulled_out, to: fitted, action: push}
variables:
- id: status
  name: status
  type: enum
  values: [idle, running, finished]
  initial: idle
  provenance: {status: verified, by: mage-library}
- id: water
  name: water in reservoir
  type: enum
  values: [empty, filled]
  initial: empty
  provenance: {status: verified, by: mage-library}
- id: ice
  name: ice in basket
  type: enum
  values: [empty, full]
  initial: empty
  provenance: {status: verified, by: mage-library}
- id: add_water_light
  name: add water indicator
  type: enum
  values: ['off', 'on']
  initial: 'off'
  provenance: {status: verified, by: mage-library}
  display: {'on': ADD WATER}
- id: ice_full_light
  name: ice full indicator
  type: enum
  values: ['off', 'on']
  initial: 'off'
  provenance: {status: verified, by: mage-library}
  display: {'on': ICE FULL}
logic:
  rules:
  - id: jug_pours_water
    when:
      water_jug: ['held:reservoir', reservoir]
    set: {water: filled}
    provenance: {status: verified, by: mage-library}
  - id: drain_open_empties
    when: {drain_plug: pulled_out}
    set: {water: empty}
    provenance: {status: verified, by: mage-library}
  - id: container_out_stops
    when:
      ice_basket: {not: in_place}
      status: running
    set: {status: idle}
    provenance: {status: verified, by: mage-library}
  - id: power_off_lights
    when: {power: 'off'}
    set: {add_water_light: 'off', ice_full_light: 'off'}
    provenance: {status: verified, by: mage-library}
  - id: add_water_light_on
    when: {power: 'on', water: empty}
    set: {add_water_light: 'on'}
    provenance: {status: verified, by: mage-library}
  - id: add_water_light_off
    when: {water: filled}
    set: {add_water_light: 'off'}
    provenance: {status: verified, by: mage-library}
  - id: ice_full_light_on
    when: {power: 'on', ice: full}
    set: {ice_full_light: 'on'}
    provenance: {status: verified, by: mage-library}
  - id: ice_full_light_off
    when: {ice: empty}
    set: {ice_full_light: 'off'}
    provenance: {status: verified, by: mage-library}
  - id: no_water_stops
    when: {water: empty, status: running}
    set: {status: idle}
    provenance: {status: verified, by: mage-library}
  - id: emptied_basket_resets
    when: {ice: empty, status: finished}
    set: {status: idle}
    provenance: {status: verified, by: mage-library}
  - id: ice_making_starts
    when: {power: 'on', water: filled, ice: empty, status: idle, ice_basket: in_place}
    set: {status: running}
    provenance: {status: verified, by: mage-library}
  program:
    status: status
    duration: {part: ice_size}
    on_finish:
      set: {status: finished, ice: full, water: empty}
objects:
- id: water_jug
  name: water jug
  initial: counter
  locations: [counter, reservoir]
locations:
- {id: counter, name: worktop}
- id: reservoir
  name: water reservoir
  access: {lid: open}
  inside: true
appearance:
  shape: box
  size: [0.225, 0.318, 0.348]
  panel: top
  color: '#2e86c1'
