schema_version: 1
id: oven_00013
category: oven
split: train
instance:
  seed: 0
  index: 13
  generator: mage-library 0.1.0
  style: mechanical
  display_name: electric oven
  specs: {Rated power: 3.3 kW, Supply voltage: 220-240 V ~ 50 Hz, Usable cavity volume: 66 L, Energy efficiency class: A+,
    Number of shelf positions: '5'}
document: {id: manual_oven_00013, brand: Zentek, model: ZE-594P, language: en, source: 'mage-library 0.1.0 (seed
    0, index 13)', file: manual.pdf, page_count: 13}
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
  type: safety
  title: Safety information
  file: pages/page-04.png
  text_file: pages/page-04.txt
  provenance: {page: 4, status: verified, by: mage-library}
- number: 5
  type: installation
  title: Before first use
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
  title: Settings table
  file: pages/page-09.png
  text_file: pages/page-09.txt
  provenance: {page: 9, status: verified, by: mage-library}
- number: 10
  type: programs_settings
  title: Programs and settings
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
  title: Before calling for service
  file: pages/page-12.png
  text_file: pages/page-12.txt
  provenance: {page: 12, status: verified, by: mage-library}
- number: 13
  type: specifications
  title: Technical specifications
  file: pages/page-13.png
  text_file: pages/page-13.txt
  provenance: {page: 13, status: verified, by: mage-library}
parts:
- id: door
  name: main oven door
  kind: door
  pages: [6, 7]
  layout: {face: front, x: 0.04, y: 0.22, w: 0.92, h: 0.74}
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
- id: function
  name: mode selector
  kind: dial
  pages: [6, 7, 9]
  layout: {face: front, x: 0.06, y: 0.04, w: 0.12, h: 0.13}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 7}
  states:
    type: discrete
    initial: 'off'
    nodes:
    - {id: 'off', label: 'off', angle: 0}
    - {id: lamp, label: oven lamp, angle: 45}
    - {id: conventional, label: top and bottom heat, angle: 90}
    - {id: fan_grill, label: turbo grill, angle: 135}
    - {id: grill, label: full grill, angle: 180}
    - {id: half_grill, label: centre grill, angle: 225}
    - {id: bottom, label: base heat, angle: 270}
    - {id: eco, label: eco hot air, angle: 315}
    - {id: defrost, label: defrost, angle: 360}
    edges:
    - {from: 'off', to: lamp, action: rotate, direction: clockwise, angle: 45}
    - {from: lamp, to: 'off', action: rotate, direction: counterclockwise, angle: 45}
    - {from: lamp, to: conventional, action: rotate, direction: clockwise, angle: 45}
    - {from: conventional, to: lamp, action: rotate, direction: counterclockwise, angle: 45}
    - {from: conventional, to: fan_grill, action: rotate, direction: clockwise, angle: 45}
    - {from: fan_grill, to: conventional, action: rotate, direction: counterclockwise, angle: 45}
    - {from: fan_grill, to: grill, action: rotate, direction: clockwise, angle: 45}
    - {from: grill, to: fan_grill, action: rotate, direction: counterclockwise, angle: 45}
    - {from: grill, to: half_grill, action: rotate, direction: clockwise, angle: 45}
    - {from: half_grill, to: grill, action: rotate, direction: counterclockwise, angle: 45}
    - {from: half_grill, to: bottom, action: rotate, direction: clockwise, angle: 45}
    - {from: bottom, to: half_grill, action: rotate, direction: counterclockwise, angle: 45}
    - {from: bottom, to: eco, action: rotate, direction: clockwise, angle: 45}
    - {from: eco, to: bottom, action: rotate, direction: counterclockwise, angle: 45}
    - {from: eco, to: defrost, action: rotate, direction: clockwise, angle: 45}
    - {from: defrost, to: eco, action: rotate, direction: counterclockwise, angle: 45}
    - {from: defrost, to: 'off', action: rotate, direction: clockwise, angle: 45}
    - {from: 'off', to: defrost, action: rotate, direction: counterclockwise, angle: 45}
- id: timer
  name: end of cooking timer
  kind: knob
  pages: [6, 7, 9]
  layout: {face: front, x: 0.44, y: 0.04, w: 0.12, h: 0.13}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 7}
  states:
    type: continuous
    quantity: time
    unit: min
    initial: time_0
    nodes:
    - {id: time_0, label: 0min, value: 0, angle: 0.0}
    - {id: time_1, label: 10min, value: 10, angle: 25.0}
    - {id: time_2, label: 20min, value: 20, angle: 50.0}
    - {id: time_3, label: 30min, value: 30, angle: 75.0}
    - {id: time_4, label: 40min, value: 40, angle: 100.0}
    - {id: time_5, label: 50min, value: 50, angle: 125.0}
    - {id: time_6, label: 60min, value: 60, angle: 150.0}
    - {id: time_7, label: 70min, value: 70, angle: 175.0}
    - {id: time_8, label: 80min, value: 80, angle: 200.0}
    - {id: time_9, label: 90min, value: 90, angle: 225.0}
    - {id: time_10, label: 100min, value: 100, angle: 250.0}
    - {id: time_11, label: 110min, value: 110, angle: 275.0}
    - {id: time_12, label: 120min, value: 120, angle: 300.0}
    edges:
    - {from: time_0, to: time_1, action: rotate, direction: clockwise, angle: 25.0}
    - {from: time_1, to: time_0, action: rotate, direction: counterclockwise, angle: 25.0}
    - {from: time_1, to: time_2, action: rotate, direction: clockwise, angle: 25.0}
    - {from: time_2, to: time_1, action: rotate, direction: counterclockwise, angle: 25.0}
    - {from: time_2, to: time_3, action: rotate, direction: clockwise, angle: 25.0}
    - {from: time_3, to: time_2, action: rotate, direction: counterclockwise, angle: 25.0}
    - {from: time_3, to: time_4, action: rotate, direction: clockwise, angle: 25.0}
    - {from: time_4, to: time_3, action: rotate, direction: counterclockwise, angle: 25.0}
    - {from: time_4, to: time_5, action: rotate, direction: clockwise, angle: 25.0}
    - {from: time_5, to: time_4, action: rotate, direction: counterclockwise, angle: 25.0}
    - {from: time_5, to: time_6, action: rotate, direction: clockwise, angle: 25.0}
    - {from: time_6, to: time_5, action: rotate, direction: counterclockwise, angle: 25.0}
    - {from: time_6, to: time_7, action: rotate, direction: clockwise, angle: 25.0}
    - {from: time_7, to: time_6, action: rotate, direction: counterclockwise, angle: 25.0}
    - {from: time_7, to: time_8, action: rotate, direction: clockwise, angle: 25.0}
    - {from: time_8, to: time_7, action: rotate, direction: counterclockwise, angle: 25.0}
    - {from: time_8, to: time_9, action: rotate, direction: clockwise, angle: 25.0}
    - {from: time_9, to: time_8, action: rotate, direction: counterclockwise, angle: 25.0}
    - {from: time_9, to: time_10, action: rotate, direction: clockwise, angle: 25.0}
    - {from: time_10, to: time_9, action: rotate, direction: counterclockwise, angle: 25.0}
    - {from: time_10, to: time_11, action: rotate, direction: clockwise, angle: 25.0}
    - {from: time_11, to: time_10, action: rotate, direction: counterclockwise, angle: 25.0}
    - {from: time_11, to: time_12, action: rotate, direction: clockwise, angle: 25.0}
    - {from: time_12, to: time_11, action: rotate, direction: counterclockwise, angle: 25.0}
- id: temperature
  name: thermostat knob
  kind: knob
  pages: [6, 8, 9]
  layout: {face: front, x: 0.78, y: 0.04, w: 0.12, h: 0.13}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 8}
  states:
    type: continuous
    quantity: temperature
    unit: °C
    initial: temperature_0
    nodes:
    - {id: temperature_0, label: '0', value: 0.0, angle: 0}
    - {id: temperature_1, label: 50°C, value: 50, angle: 15}
    - {id: temperature_2, label: 70°C, value: 70, angle: 30}
    - {id: temperature_3, label: 90°C, value: 90, angle: 45}
    - {id: temperature_4, label: 110°C, value: 110, angle: 60}
    - {id: temperature_5, label: 130°C, value: 130, angle: 75}
    - {id: temperature_6, label: 150°C, value: 150, angle: 90}
    - {id: temperature_7, label: 170°C, value: 170, angle: 105}
    - {id: temperature_8, label: 190°C, value: 190, angle: 120}
    - {id: temperature_9, label: 210°C, value: 210, angle: 135}
    - {id: temperature_10, label: 230°C, value: 230, angle: 150}
    edges:
    - {from: temperature_0, to: temperature_1, action: rotate, direction: clockwise, angle: 15}
    - {from: temperature_1, to: temperature_0, action: rotate, direction: counterclockwise, angle: 15}
    - {from: temperature_1, to: temperature_2, action: rotate, direction: clockwise, angle: 15}
    - {from: temperature_2, to: temperature_1, action: rotate, direction: counterclockwise, angle: 15}
    - {from: temperature_2, to: temperature_3, action: rotate, direction: clockwise, angle: 15}
    - {from: temperature_3, to: temperature_2, action: rotate, direction: counterclockwise, angle: 15}
    - {from: temperature_3, to: temperature_4, action: rotate, direction: clockwise, angle: 15}
    - {from: temperature_4, to: temperature_3, action: rotate, direction: counterclockwise, angle: 15}
    - {from: temperature_4, to: temperature_5, action: rotate, direction: clockwise, angle: 15}
    - {from: temperature_5, to: temperature_4, action: rotate, direction: counterclockwise, angle: 15}
    - {from: temperature_5, to: temperature_6, action: rotate, direction: clockwise, angle: 15}
    - {from: temperature_6, to: temperature_5, action: rotate, direction: counterclockwise, angle: 15}
    - {from: temperature_6, to: temperature_7, action: rotate, direction: clockwise, angle: 15}
    - {from: temperature_7, to: temperature_6, action: rotate, direction: counterclockwise, angle: 15}
    - {from: temperature_7, to: temperature_8, action: rotate, direction: clockwise, angle: 15}
    - {from: temperature_8, to: temperature_7, action: rotate, direction: counterclockwise, angle: 15}
    - {from: temperature_8, to: temperature_9, action: rotate, direction: clockwise, angle: 15}
    - {from: temperature_9, to: temperature_8, action: rotate, direction: counterclockwise, angle: 15}
    - {from: temperature_9, to: temperature_10, action: rotate, direction: clockwise, angle: 15}
    - {from: temperature_10, to: temperature_9, action: rotate, direction: counterclockwise, angle: 15}
variables:
- id: status
  name: status
  type: enum
  values: [idle, running, finished]
  initial: idle
  provenance: {status: verified, by: mage-library}
logic:
  rules:
  - id: timer_starts_cooking
    when:
      function: &id001 [conventional, fan_grill, grill, half_grill, bottom, eco]
      timer: {not: time_0}
      temperature: {not: temperature_0}
      status: [idle, finished]
    set: {status: running}
    provenance: {status: verified, by: mage-library}
  - id: defrost_runs_on_timer
    when:
      function: defrost
      timer: {not: time_0}
      status: [idle, finished]
    set: {status: running}
    provenance: {status: verified, by: mage-library}
  - id: switching_off_stops
    when:
      function:
        not: [conventional, fan_grill, grill, half_grill, bottom, eco, defrost]
      status: running
    set: {status: idle}
    provenance: {status: verified, by: mage-library}
  - id: timer_to_zero_stops
    when: {timer: time_0, status: running}
    set: {status: idle}
    provenance: {status: verified, by: mage-library}
  - id: thermostat_off_stops
    when:
      temperature: temperature_0
      function: *id001
      status: running
    set: {status: idle}
    provenance: {status: verified, by: mage-library}
  program:
    status: status
    duration: {part: timer}
    on_finish:
      set: {status: finished, timer: time_0}
objects:
- id: casserole
  name: casserole dish
  initial: counter
  locations: [counter, shelf_3, shelf_4]
locations:
- {id: counter, name: worktop}
- id: shelf_3
  name: rack position 3
  access: {door: open}
  inside: true
- id: shelf_4
  name: rack position 4
  access: {door: open}
  inside: true
appearance:
  shape: box
  size: [0.595, 0.553, 0.595]
  color: '#f2f2f2'
  panel: top
  window: true
