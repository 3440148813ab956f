schema_version: 1
id: air_fryer_00012
category: air_fryer
split: train
instance:
  seed: 0
  index: 12
  generator: mage-library 0.1.0
  style: dial_display
  display_name: air fryer
  specs: {Rated power: 1500 W, Rated voltage: 120 V ~ 60 Hz, Basket capacity: 3.5 L, Temperature range: 40-200 °C,
    Timer: 1-45 min, Net weight: 5.2 kg}
document: {id: manual_air_fryer_00012, brand: Quintra, model: QU-122M, language: en, source: 'mage-library 0.1.0
    (seed 0, index 12)', file: manual.pdf, page_count: 15}
pages:
- number: 1
  type: cover
  title: Instruction manual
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
  type: safety
  title: Safety warnings
  file: pages/page-03.png
  text_file: pages/page-03.txt
  provenance: {page: 3, status: verified, by: mage-library}
- number: 4
  type: safety
  title: Important safety instructions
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
  type: installation
  title: Installation
  file: pages/page-06.png
  text_file: pages/page-06.txt
  provenance: {page: 6, status: verified, by: mage-library}
- number: 7
  type: product_overview
  title: Know your appliance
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
  title: Using your appliance
  file: pages/page-09.png
  text_file: pages/page-09.txt
  provenance: {page: 9, status: verified, by: mage-library}
- number: 10
  type: operating_instructions
  title: Operating instructions
  file: pages/page-10.png
  text_file: pages/page-10.txt
  provenance: {page: 10, status: verified, by: mage-library}
- number: 11
  type: programs_settings
  title: Programme chart
  file: pages/page-11.png
  text_file: pages/page-11.txt
  provenance: {page: 11, status: verified, by: mage-library}
- number: 12
  type: cleaning_maintenance
  title: Cleaning and care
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
  type: troubleshooting
  title: Before calling for service
  file: pages/page-14.png
  text_file: pages/page-14.txt
  provenance: {page: 14, status: verified, by: mage-library}
- number: 15
  type: specifications
  title: Product data
  file: pages/page-15.png
  text_file: pages/page-15.txt
  provenance: {page: 15, status: verified, by: mage-library}
parts:
- id: drawer
  name: frying drawer
  kind: drawer
  pages: [7, 8]
  layout: {face: front, x: 0.12, y: 0.45, w: 0.76, h: 0.5}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 8}
  states:
    type: binary
    initial: in
    nodes:
    - {id: in, label: pushed in}
    - {id: out, label: pulled out}
    edges:
    - {from: in, to: out, action: pull}
    - {from: out, to: in, action: push}
- id: power
  name: power button
  kind: button
  pages: [7, 8]
  layout: {face: front, x: 0.78, y: 0.04, w: 0.12, h: 0.08}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 8}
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
- id: display
  name: digital display
  kind: display
  pages: [7, 8]
  layout: {face: front, x: 0.38, y: 0.26, w: 0.24, h: 0.14}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 8}
  shows: [time_dial, set_temp, program, status]
  lit: {power: 'on'}
  states: {type: display}
- id: program
  name: program key
  kind: button
  pages: [7, 9, 11]
  layout: {face: front, x: 0.08, y: 0.1, w: 0.14, h: 0.1}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 9}
  states:
    type: discrete
    initial: air_fry
    nodes:
    - {id: air_fry, label: air fry}
    - {id: roast, label: roast}
    - {id: bake, label: bake}
    - {id: dehydrate, label: dehydrate}
    edges:
    - from: air_fry
      to: roast
      action: press
      requires:
        status: &id001 [idle, finished]
      effects:
        set: {set_temp: t180}
    - from: roast
      to: bake
      action: press
      requires:
        status: *id001
      effects:
        set: {set_temp: t160}
    - from: bake
      to: dehydrate
      action: press
      requires:
        status: *id001
      effects:
        set: {set_temp: t60}
    - from: dehydrate
      to: air_fry
      action: press
      requires:
        status: *id001
      effects:
        set: {set_temp: t200}
- id: temp_up
  name: temperature up arrow
  kind: button
  pages: [7, 9]
  layout: {face: front, x: 0.24, y: 0.04, w: 0.12, h: 0.08}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 9}
  states:
    type: momentary
    edges:
    - action: press
      when: {set_temp: t40}
      effects:
        set: {set_temp: t60}
    - action: press
      when: {set_temp: t60}
      effects:
        set: {set_temp: t80}
    - action: press
      when: {set_temp: t80}
      effects:
        set: {set_temp: t100}
    - action: press
      when: {set_temp: t100}
      effects:
        set: {set_temp: t120}
    - action: press
      when: {set_temp: t120}
      effects:
        set: {set_temp: t140}
    - action: press
      when: {set_temp: t140}
      effects:
        set: {set_temp: t160}
    - action: press
      when: {set_temp: t160}
      effects:
        set: {set_temp: t180}
    - action: press
      when: {set_temp: t180}
      effects:
        set: {set_temp: t200}
    max_presses: 8
- id: temp_down
  name: temperature down arrow
  kind: button
  pages: [7, 9]
  layout: {face: front, x: 0.24, y: 0.24, w: 0.12, h: 0.08}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 9}
  states:
    type: momentary
    edges:
    - action: press
      when: {set_temp: t60}
      effects:
        set: {set_temp: t40}
    - action: press
      when: {set_temp: t80}
      effects:
        set: {set_temp: t60}
    - action: press
      when: {set_temp: t100}
      effects:
        set: {set_temp: t80}
    - action: press
      when: {set_temp: t120}
      effects:
        set: {set_temp: t100}
    - action: press
      when: {set_temp: t140}
      effects:
        set: {set_temp: t120}
    - action: press
      when: {set_temp: t160}
      effects:
        set: {set_temp: t140}
    - action: press
      when: {set_temp: t180}
      effects:
        set: {set_temp: t160}
    - action: press
      when: {set_temp: t200}
      effects:
        set: {set_temp: t180}
    max_presses: 8
- id: time_dial
  name: time adjust dial
  kind: dial
  pages: [7, 10, 11]
  layout: {face: front, x: 0.42, y: 0.06, w: 0.16, h: 0.18}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 10}
  states:
    type: continuous
    quantity: time
    unit: min
    initial: time_0
    nodes:
    - {id: time_0, label: 0min, value: 0, angle: 0}
    - {id: time_1, label: 5min, value: 5, angle: 15}
    - {id: time_2, label: 10min, value: 10, angle: 30}
    - {id: time_3, label: 15min, value: 15, angle: 45}
    - {id: time_4, label: 20min, value: 20, angle: 60}
    - {id: time_5, label: 25min, value: 25, angle: 75}
    - {id: time_6, label: 30min, value: 30, angle: 90}
    - {id: time_7, label: 35min, value: 35, angle: 105}
    - {id: time_8, label: 40min, value: 40, angle: 120}
    - {id: time_9, label: 45min, value: 45, angle: 135}
    edges:
    - {from: time_0, to: time_1, action: rotate, direction: clockwise, angle: 15}
    - {from: time_1, to: time_0, action: rotate, direction: counterclockwise, angle: 15}
    - {from: time_1, to: time_2, action: rotate, direction: clockwise, angle: 15}
    - {from: time_2, to: time_1, action: rotate, direction: counterclockwise, angle: 15}
    - {from: time_2, to: time_3, action: rotate, direction: clockwise, angle: 15}
    - {from: time_3, to: time_2, action: rotate, direction: counterclockwise, angle: 15}
    - {from: time_3, to: time_4, action: rotate, direction: clockwise, angle: 15}
    - {from: time_4, to: time_3, action: rotate, direction: counterclockwise, angle: 15}
    - {from: time_4, to: time_5, action: rotate, direction: clockwise, angle: 15}
    - {from: time_5, to: time_4, action: rotate, direction: counterclockwise, angle: 15}
    - {from: time_5, to: time_6, action: rotate, direction: clockwise, angle: 15}
    - {from: time_6, to: time_5, action: rotate, direction: counterclockwise, angle: 15}
    - {from: time_6, to: time_7, action: rotate, direction: clockwise, angle: 15}
    - {from: time_7, to: time_6, action: rotate, direction: counterclockwise, angle: 15}
    - {from: time_7, to: time_8, action: rotate, direction: clockwise, angle: 15}
    - {from: time_8, to: time_7, action: rotate, direction: counterclockwise, angle: 15}
    - {from: time_8, to: time_9, action: rotate, direction: clockwise, angle: 15}
    - {from: time_9, to: time_8, action: rotate, direction: counterclockwise, angle: 15}
- id: start
  name: start/stop key
  kind: button
  pages: [7, 10]
  layout: {face: front, x: 0.78, y: 0.24, w: 0.12, h: 0.1}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 10}
  states:
    type: momentary
    edges:
    - action: press
      when:
        status: [idle, finished, paused]
      requires:
        drawer: in
        time_dial: {not: time_0}
      message: push the drawer in and set a cooking time first
      effects:
        set: {status: running}
    - action: press
      when: {status: running}
      effects:
        set: {status: paused}
    max_presses: 2
variables:
- id: status
  name: status
  type: enum
  values: [idle, running, paused, finished]
  initial: idle
  provenance: {status: verified, by: mage-library}
- id: set_temp
  name: set temperature
  type: enum
  values: [t40, t60, t80, t100, t120, t140, t160, t180, t200]
  initial: t200
  provenance: {status: verified, by: mage-library}
  display: {t40: 40°C, t60: 60°C, t80: 80°C, t100: 100°C, t120: 120°C, t140: 140°C, t160: 160°C, t180: 180°C, t200: 200°C}
logic:
  interlocks:
  - id: power_off_blocks_keys
    when: {power: 'off'}
    blocks:
      all_except: [power, drawer]
    message: the display is off; press the power key first
    provenance: {status: verified, by: mage-library}
  rules:
  - id: time_zero_stops
    when:
      time_dial: time_0
      status: [running, paused]
    set: {status: idle}
    provenance: {status: verified, by: mage-library}
  - id: drawer_out_pauses
    when: {drawer: out, status: running}
    set: {status: paused}
    provenance: {status: verified, by: mage-library}
  - id: drawer_back_resumes
    when: {drawer: in, status: paused}
    set: {status: running}
    provenance: {status: verified, by: mage-library}
  program:
    status: status
    duration: {part: time_dial}
objects:
- id: vegetables
  name: vegetable pieces
  initial: counter
  locations: [counter, basket]
locations:
- {id: counter, name: counter}
- id: basket
  name: basket
  access: {drawer: out}
  inside: true
appearance:
  shape: cylinder
  size: [0.302, 0.352, 0.318]
  color: '#f5f5f5'
  panel: front
