schema_version: 1
id: mixer_00012
category: mixer
split: train
instance:
  seed: 0
  index: 12
  generator: mage-library 0.1.0
  style: hand_mixer
  display_name: mixer
  specs: {Rated power: 350 W, Rated voltage: 220-240 V ~ 50/60 Hz, Speed settings: 5 speeds + turbo, Accessories: '2
      beaters, 2 dough hooks', Maximum operating time: 10 min}
document: {id: manual_mixer_00012, brand: Sorensen, model: SO-392R, language: en, source: 'mage-library 0.1.0 (seed
    0, index 12)', file: manual.pdf, page_count: 13}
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
  title: Safety warnings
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
  title: Before first use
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
  title: Programme chart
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
  title: Problems and solutions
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
- id: speed
  name: speed slider
  kind: slider
  pages: [7, 8, 9]
  layout: {face: top, x: 0.35, y: 0.2, w: 0.3, h: 0.12}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 8}
  states:
    type: discrete
    initial: 'off'
    nodes:
    - {id: 'off', label: '0'}
    - {id: s1, label: '1'}
    - {id: s2, label: '2'}
    - {id: s3, label: '3'}
    - {id: s4, label: '4'}
    - {id: s5, label: '5'}
    edges:
    - {from: 'off', to: s1, action: set}
    - {from: 'off', to: s2, action: set}
    - {from: 'off', to: s3, action: set}
    - {from: 'off', to: s4, action: set}
    - {from: 'off', to: s5, action: set}
    - {from: s1, to: 'off', action: set}
    - {from: s1, to: s2, action: set}
    - {from: s1, to: s3, action: set}
    - {from: s1, to: s4, action: set}
    - {from: s1, to: s5, action: set}
    - {from: s2, to: 'off', action: set}
    - {from: s2, to: s1, action: set}
    - {from: s2, to: s3, action: set}
    - {from: s2, to: s4, action: set}
    - {from: s2, to: s5, action: set}
    - {from: s3, to: 'off', action: set}
    - {from: s3, to: s1, action: set}
    - {from: s3, to: s2, action: set}
    - {from: s3, to: s4, action: set}
    - {from: s3, to: s5, action: set}
    - {from: s4, to: 'off', action: set}
    - {from: s4, to: s1, action: set}
    - {from: s4, to: s2, action: set}
    - {from: s4, to: s3, action: set}
    - {from: s4, to: s5, action: set}
    - {from: s5, to: 'off', action: set}
    - {from: s5, to: s1, action: set}
    - {from: s5, to: s2, action: set}
    - {from: s5, to: s3, action: set}
    - {from: s5, to: s4, action: set}
- id: turbo
  name: boost button
  kind: button
  pages: [7, 8]
  layout: {face: top, x: 0.4, y: 0.4, w: 0.2, h: 0.1}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 8}
  states:
    type: momentary
    edges:
    - action: hold
      duration: 2s
      requires:
        speed: {not: 'off'}
      message: turbo works while the mixer is running
- id: eject
  name: beater eject button
  kind: button
  pages: [7, 8]
  layout: {face: top, x: 0.38, y: 0.6, w: 0.24, h: 0.1}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 8}
  states:
    type: momentary
    edges:
    - action: press
      when: {beaters: sockets}
      requires: {speed: 'off'}
      message: set the speed switch to 0 before ejecting the beaters
      effects:
        set: {beaters: counter}
objects:
- id: beaters
  name: dough hooks
  initial: counter
  locations: [counter, sockets]
locations:
- {id: counter, name: counter}
- id: sockets
  name: beater sockets
  access: {speed: 'off'}
appearance:
  shape: handheld
  size: [0.081, 0.218, 0.15]
  color: '#e5c100'
  panel: top
