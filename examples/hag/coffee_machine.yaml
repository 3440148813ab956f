schema_version: 1
id: coffee_machine_00012
category: coffee_machine
split: train
instance:
  seed: 0
  index: 12
  generator: mage-library 0.1.0
  style: bean_to_cup_dials
  display_name: coffee machine
  specs: {Rated power: 1100 W, Rated voltage: 220-240 V ~ 50/60 Hz, Pump pressure: 15 bar, Water tank capacity: 1.8
      L, Dimensions W x D x H: 254 x 413 x 336 mm, Bean container capacity: 250 g}
document: {id: manual_coffee_machine_00012, brand: Verano, model: VE-758K, language: en, source: 'mage-library 0.1.0
    (seed 0, index 12)', file: manual.pdf, page_count: 17}
pages:
- number: 1
  type: cover
  title: User manual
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
  type: safety
  title: Safety information
  file: pages/page-03.png
  text_file: pages/page-03.txt
  provenance: {page: 3, status: verified, by: mage-library}
- number: 4
  type: installation
  title: Installation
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
  title: Product diagram
  file: pages/page-06.png
  text_file: pages/page-06.txt
  provenance: {page: 6, status: verified, by: mage-library}
- number: 7
  type: operating_instructions
  title: How to use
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
  title: Operation
  file: pages/page-09.png
  text_file: pages/page-09.txt
  provenance: {page: 9, status: verified, by: mage-library}
- number: 10
  type: operating_instructions
  title: Operation
  file: pages/page-10.png
  text_file: pages/page-10.txt
  provenance: {page: 10, status: verified, by: mage-library}
- number: 11
  type: programs_settings
  title: Settings table
  file: pages/page-11.png
  text_file: pages/page-11.txt
  provenance: {page: 11, status: verified, by: mage-library}
- number: 12
  type: programs_settings
  title: Programme chart
  file: pages/page-12.png
  text_file: pages/page-12.txt
  provenance: {page: 12, status: verified, by: mage-library}
- number: 13
  type: cleaning_maintenance
  title: Cleaning and care
  file: pages/page-13.png
  text_file: pages/page-13.txt
  provenance: {page: 13, status: verified, by: mage-library}
- number: 14
  type: cleaning_maintenance
  title: Cleaning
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
  type: troubleshooting
  title: Troubleshooting
  file: pages/page-16.png
  text_file: pages/page-16.txt
  provenance: {page: 16, status: verified, by: mage-library}
- number: 17
  type: specifications
  title: Technical specifications
  file: pages/page-17.png
  text_file: pages/page-17.txt
  provenance: {page: 17, status: verified, by: mage-library}
parts:
- id: power
  name: standby button
  kind: button
  pages: [6, 7]
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 7}
  states:
    type: binary
    initial: 'off'
    nodes:
    - {id: 'off', label: 'off'}
    - {id: 'on', label: 'on'}
    edges:
    - {from: 'off', to: 'on', action: press}
    - from: 'on'
      to: 'off'
      action: press
      effects:
        set: {status: idle}
  layout: {face: front, x: 0.119, y: 0.06, w: 0.09, h: 0.06}
- id: one_cup
  name: 1 cup button
  kind: button
  pages: [6, 7]
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 7}
  states:
    type: momentary
    edges:
    - action: press
      when: {status: running, cups: one}
      effects:
        set: {status: idle}
    - action: press
      when:
        status: [idle, finished]
      requires: &id001 {water_tank: fitted, drip_tray: pushed_in, steam: closed}
      message: fit the water tank and drip tray and close the steam knob first
      effects:
        set: {status: running, cups: one}
  layout: {face: front, x: 0.287, y: 0.06, w: 0.09, h: 0.06}
- id: two_cups
  name: double cup button
  kind: button
  pages: [6, 8]
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 8}
  states:
    type: momentary
    edges:
    - action: press
      when: {status: running, cups: two}
      effects:
        set: {status: idle}
    - action: press
      when:
        status: [idle, finished]
      requires: *id001
      message: fit the water tank and drip tray and close the steam knob first
      effects:
        set: {status: running, cups: two}
  layout: {face: front, x: 0.455, y: 0.06, w: 0.09, h: 0.06}
- id: flavour
  name: coffee flavour dial
  kind: dial
  pages: [6, 8, 11]
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 8}
  states:
    type: discrete
    initial: beans_3
    nodes:
    - {id: beans_1, label: 1 bean, angle: 0}
    - {id: beans_2, label: 2 beans, angle: 45}
    - {id: beans_3, label: 3 beans, angle: 90}
    - {id: beans_4, label: 4 beans, angle: 135}
    - {id: beans_5, label: 5 beans, angle: 180}
    edges:
    - {from: beans_1, to: beans_2, action: rotate, direction: clockwise, angle: 45}
    - {from: beans_2, to: beans_1, action: rotate, direction: counterclockwise, angle: 45}
    - {from: beans_2, to: beans_3, action: rotate, direction: clockwise, angle: 45}
    - {from: beans_3, to: beans_2, action: rotate, direction: counterclockwise, angle: 45}
    - {from: beans_3, to: beans_4, action: rotate, direction: clockwise, angle: 45}
    - {from: beans_4, to: beans_3, action: rotate, direction: counterclockwise, angle: 45}
    - {from: beans_4, to: beans_5, action: rotate, direction: clockwise, angle: 45}
    - {from: beans_5, to: beans_4, action: rotate, direction: counterclockwise, angle: 45}
  layout: {face: front, x: 0.608, y: 0.06, w: 0.12, h: 0.1}
- id: quantity
  name: cup size knob
  kind: knob
  pages: [6, 9, 11]
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 9}
  states:
    type: continuous
    quantity: volume
    unit: ml
    initial: volume_2
    nodes:
    - {id: volume_0, label: 30 ml, value: 30.0, angle: 0}
    - {id: volume_1, label: 50 ml, value: 50.0, angle: 40}
    - {id: volume_2, label: 80 ml, value: 80.0, angle: 80}
    - {id: volume_3, label: 110 ml, value: 110.0, angle: 120}
    - {id: volume_4, label: 140 ml, value: 140.0, angle: 160}
    - {id: volume_5, label: 170 ml, value: 170.0, angle: 200}
    - {id: volume_6, label: 200 ml, value: 200.0, angle: 240}
    edges:
    - from: volume_0
      to: volume_1
      action: rotate
      direction: clockwise
      angle: 40
      requires:
        status: &id002 [idle, finished]
      message: wait until the delivery has finished or stop it first
    - from: volume_1
      to: volume_0
      action: rotate
      direction: counterclockwise
      angle: 40
      requires:
        status: *id002
      message: wait until the delivery has finished or stop it first
    - from: volume_1
      to: volume_2
      action: rotate
      direction: clockwise
      angle: 40
      requires:
        status: *id002
      message: wait until the delivery has finished or stop it first
    - from: volume_2
      to: volume_1
      action: rotate
      direction: counterclockwise
      angle: 40
      requires:
        status: *id002
      message: wait until the delivery has finished or stop it first
    - from: volume_2
      to: volume_3
      action: rotate
      direction: clockwise
      angle: 40
      requires:
        status: *id002
      message: wait until the delivery has finished or stop it first
    - from: volume_3
      to: volume_2
      action: rotate
      direction: counterclockwise
      angle: 40
      requires:
        status: *id002
      message: wait until the delivery has finished or stop it first
    - from: volume_3
      to: volume_4
      action: rotate
      direction: clockwise
      angle: 40
      requires:
        status: *id002
      message: wait until the delivery has finished or stop it first
    - from: volume_4
      to: volume_3
      action: rotate
      direction: counterclockwise
      angle: 40
      requires:
        status: *id002
      message: wait until the delivery has finished or stop it first
    - from: volume_4
      to: volume_5
      action: rotate
      direction: clockwise
      angle: 40
      requires:
        status: *id002
      message: wait until the delivery has finished or stop it first
    - from: volume_5
      to: volume_4
      action: rotate
      direction: counterclockwise
      angle: 40
      requires:
        status: *id002
      message: wait until the delivery has finished or stop it first
    - from: volume_5
      to: volume_6
      action: rotate
      direction: clockwise
      angle: 40
      requires:
        status: *id002
      message: wait until the delivery has finished or stop it first
    - from: volume_6
      to: volume_5
      action: rotate
      direction: counterclockwise
      angle: 40
      requires:
        status: *id002
      message: wait until the delivery has finished or stop it first
  layout: {face: front, x: 0.776, y: 0.06, w: 0.12, h: 0.1}
- id: steam
  name: steam knob
  kind: dial
  pages: [6, 9, 11]
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 9}
  states:
    type: discrete
    initial: closed
    nodes:
    - {id: closed, label: closed, angle: 0}
    - {id: open, label: steam open, angle: 180}
    edges:
    - {from: closed, to: open, action: rotate, direction: counterclockwise, angle: 180}
    - {from: open, to: closed, action: rotate, direction: clockwise, angle: 180}
  layout: {face: side, x: 0.1, y: 0.1, w: 0.18, h: 0.14}
- id: water_tank
  name: water tank
  kind: other
  pages: [6, 10]
  layout: {face: side, x: 0.55, y: 0.1, w: 0.4, h: 0.6}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 10}
  states:
    type: binary
    initial: fitted
    nodes:
    - {id: fitted, label: fitted}
    - {id: removed, label: lifted out}
    edges:
    - {from: fitted, to: removed, action: lift}
    - {from: removed, to: fitted, action: lower}
- id: drip_tray
  name: drip tray
  kind: tray
  pages: [6, 10]
  layout: {face: front, x: 0.25, y: 0.86, w: 0.5, h: 0.1}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 10}
  states:
    type: binary
    initial: pushed_in
    nodes:
    - {id: pushed_in, label: pushed in}
    - {id: pulled_out, label: pulled out}
    edges:
    - from: pushed_in
      to: pulled_out
      action: pull
      requires:
        cup: {not: cup_grid}
      message: take the cup off the cup grid first
    - {from: pulled_out, to: pushed_in, action: push}
variables:
- id: status
  name: status
  type: enum
  values: [idle, running, finished]
  initial: idle
  provenance: {status: verified, by: mage-library}
- id: cups
  name: cups being made
  type: enum
  values: [one, two]
  initial: one
  provenance: {status: verified, by: mage-library}
logic:
  interlocks:
  - id: power_off_blocks_panel
    when: {power: 'off'}
    blocks:
      all_except: [power, water_tank, drip_tray]
    message: the machine is off; press the on/off button first
    provenance: {status: verified, by: mage-library}
  rules:
  - id: tank_removed_stops
    when: {water_tank: removed, status: running}
    set: {status: idle}
    provenance: {status: verified, by: mage-library}
  - id: tray_removed_stops
    when: {drip_tray: pulled_out, status: running}
    set: {status: idle}
    provenance: {status: verified, by: mage-library}
  program:
    status: status
    duration: {value: 40s}
    on_finish:
      set: {status: finished}
objects:
- id: cup
  name: espresso cup
  initial: counter
  locations: [counter, cup_grid]
locations:
- {id: counter, name: counter}
- id: cup_grid
  name: cup support
  access: {drip_tray: pushed_in}
appearance:
  shape: box
  size: [0.254, 0.413, 0.336]
  panel: front
  color: '#8b0000'
