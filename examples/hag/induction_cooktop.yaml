schema_version: 1
id: induction_cooktop_00012
category: induction_cooktop
split: train
instance:
  seed: 0
  index: 12
  generator: mage-library 0.1.0
  style: zone_sliders
  display_name: induction hob
  specs: {Total connected load: 3.5 kW, Rated voltage: 220-240 V ~ 50/60 Hz, Number of cooking zones: '2', Power levels: 1-9
      + boost, Cookware: 'ferromagnetic base, minimum diameter 12 cm', Built-in dimensions: 360 x 500 mm, Left zone: '180
      mm, 1.8 kW / boost 2.5 kW', Right zone: '210 mm, 1.4 kW / boost 3.1 kW'}
document: {id: manual_induction_cooktop_00012, brand: Tamura, model: TA-977N, language: en, source: 'mage-library
    0.1.0 (seed 0, index 12)', file: manual.pdf, page_count: 15}
pages:
- number: 1
  type: cover
  title: Owner's manual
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
  title: Safety warnings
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
  type: installation
  title: Before first use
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
  title: Operating instructions
  file: pages/page-07.png
  text_file: pages/page-07.txt
  provenance: {page: 7, status: verified, by: mage-library}
- number: 8
  type: operating_instructions
  title: Operation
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
  title: Operation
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
  title: Cleaning and care
  file: pages/page-12.png
  text_file: pages/page-12.txt
  provenance: {page: 12, status: verified, by: mage-library}
- number: 13
  type: cleaning_maintenance
  title: Cleaning
  file: pages/page-13.png
  text_file: pages/page-13.txt
  provenance: {page: 13, status: verified, by: mage-library}
- number: 14
  type: troubleshooting
  title: Fault finding
  file: pages/page-14.png
  text_file: pages/page-14.txt
  provenance: {page: 14, status: verified, by: mage-library}
- number: 15
  type: specifications
  title: Technical data
  file: pages/page-15.png
  text_file: pages/page-15.txt
  provenance: {page: 15, status: verified, by: mage-library}
parts:
- id: main
  name: on/off key
  kind: button
  pages: [6, 7]
  layout: {face: top, x: 0.05, y: 0.86, w: 0.08, h: 0.1}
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
        set: {slider_l: lv0, slider_r: lv0, timer: 'off', status: idle}
- id: slider_l
  name: left zone slider
  kind: slider
  pages: [6, 7, 11]
  layout: {face: top, x: 0.15, y: 0.76, w: 0.32, h: 0.07}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 7}
  states:
    type: discrete
    initial: lv0
    nodes:
    - {id: lv0, label: '0'}
    - {id: lv1, label: '1'}
    - {id: lv2, label: '2'}
    - {id: lv3, label: '3'}
    - {id: lv4, label: '4'}
    - {id: lv5, label: '5'}
    - {id: lv6, label: '6'}
    - {id: lv7, label: '7'}
    - {id: lv8, label: '8'}
    - {id: lv9, label: '9'}
    - {id: boost, label: P}
    edges:
    - from: lv0
      to: lv1
      action: set
      requires: {casserole: zone_l}
      message: no pan detected on the zone; put a pan on it first
    - from: lv0
      to: lv2
      action: set
      requires: {casserole: zone_l}
      message: no pan detected on the zone; put a pan on it first
    - from: lv0
      to: lv3
      action: set
      requires: {casserole: zone_l}
      message: no pan detected on the zone; put a pan on it first
    - from: lv0
      to: lv4
      action: set
      requires: {casserole: zone_l}
      message: no pan detected on the zone; put a pan on it first
    - from: lv0
      to: lv5
      action: set
      requires: {casserole: zone_l}
      message: no pan detected on the zone; put a pan on it first
    - from: lv0
      to: lv6
      action: set
      requires: {casserole: zone_l}
      message: no pan detected on the zone; put a pan on it first
    - from: lv0
      to: lv7
      action: set
      requires: {casserole: zone_l}
      message: no pan detected on the zone; put a pan on it first
    - from: lv0
      to: lv8
      action: set
      requires: {casserole: zone_l}
      message: no pan detected on the zone; put a pan on it first
    - from: lv0
      to: lv9
      action: set
      requires: {casserole: zone_l}
      message: no pan detected on the zone; put a pan on it first
    - from: lv0
      to: boost
      action: set
      requires: {casserole: zone_l}
      message: no pan detected on the zone; put a pan on it first
    - {from: lv1, to: lv0, action: set}
    - from: lv1
      to: lv2
      action: set
      requires: {casserole: zone_l}
      message: no pan detected on the zone; put a pan on it first
    - from: lv1
      to: lv3
      action: set
      requires: {casserole: zone_l}
      message: no pan detected on the zone; put a pan on it first
    - from: lv1
      to: lv4
      action: set
      requires: {casserole: zone_l}
      message: no pan detected on the zone; put a pan on it first
    - from: lv1
      to: lv5
      action: set
      requires: {casserole: zone_l}
      message: no pan detected on the zone; put a pan on it first
    - from: lv1
      to: lv6
      action: set
      requires: {casserole: zone_l}
      message: no pan detected on the zone; put a pan on it first
    - from: lv1
      to: lv7
      action: set
      requires: {casserole: zone_l}
      message: no pan detected on the zone; put a pan on it first
    - from: lv1
      to: lv8
      action: set
      requires: {casserole: zone_l}
      message: no pan detected on the zone; put a pan on it first
    - from: lv1
      to: lv9
      action: set
      requires: {casserole: zone_l}
      message: no pan detected on the zone; put a pan on it first
    - from: lv1
      to: boost
      action: set
      requires: {casserole: zone_l}
      message: no pan detected on the zone; put a pan on it first
    - {from: lv2, to: lv0, action: set}
    - from: lv2
      to: lv1
      action: set
      requires: {casserole: zone_l}
      message: no pan detected on the zone; put a pan on it first
    - from: lv2
      to: lv3
      action: set
      requires: {casserole: zone_l}
      message: no pan detected on the zone; put a pan on it first
    - from: lv2
      to: lv4
      action: set
      requires: {casserole: zone_l}
      message: no pan detected on the zone; put a pan on it first
    - from: lv2
      to: lv5
      action: set
      requires: {casserole: zone_l}
      message: no pan detected on the zone; put a pan on it first
    - from: lv2
      to: lv6
      action: set
      requires: {casserole: zone_l}
      message: no pan detected on the zone; put a pan on it first
    - from: lv2
      to: lv7
      action: set
      requires: {casserole: zone_l}
      message: no pan detected on the zone; put a pan on it first
    - from: lv2
      to: lv8
      action: set
      requires: {casserole: zone_l}
      message: no pan detected on the zone; put a pan on it first
    - from: lv2
      to: lv9
      action: set
      requires: {casserole: zone_l}
      message: no pan detected on the zone; put a pan on it first
    - from: lv2
      to: boost
      action: set
      requires: {casserole: zone_l}
      message: no pan detected on the zone; put a pan on it first
    - {from: lv3, to: lv0, action: set}
    - from: lv3
      to: lv1
      action: set
      requires: {casserole: zone_l}
      message: no pan detected on the zone; put a pan on it first
    - from: lv3
      to: lv2
      action: set
      requires: {casserole: zone_l}
      message: no pan detected on the zone; put a pan on it first
    - from: lv3
      to: lv4
      action: set
      requires: {casserole: zone_l}
      message: no pan detected on the zone; put a pan on it first
    - from: lv3
      to: lv5
      action: set
      requires: {casserole: zone_l}
      message: no pan detected on the zone; put a pan on it first
    - from: lv3
      to: lv6
      action: set
      requires: {casserole: zone_l}
      message: no pan detected on the zone; put a pan on it first
    - from: lv3
      to: lv7
      action: set
      requires: {casserole: zone_l}
      message: no pan detected on the zone; put a pan on it first
    - from: lv3
      to: lv8
      action: set
      requires: {casserole: zone_l}
      message: no pan detected on the zone; put a pan on it first
    - from: lv3
      to: lv9
      action: set
      requires: {casserole: zone_l}
      message: no pan detected on the zone; put a pan on it first
    - from: lv3
      to: boost
      action: set
      requires: {casserole: zone_l}
      message: no pan detected on the zone; put a pan on it first
    - {from: lv4, to: lv0, action: set}
    - from: lv4
      to: lv1
      action: set
      requires: {casserole: zone_l}
      message: no pan detected on the zone; put a pan on it first
    - from: lv4
      to: lv2
      action: set
      requires: {casserole: zone_l}
      message: no pan detected on the zone; put a pan on it first
    - from: lv4
      to: lv3
      action: set
      requires: {casserole: zone_l}
      message: no pan detected on the zone; put a pan on it first
    - from: lv4
      to: lv5
      action: set
      requires: {casserole: zone_l}
      message: no pan detected on the zone; put a pan on it first
    - from: lv4
      to: lv6
      action: set
      requires: {casserole: zone_l}
      message: no pan detected on the zone; put a pan on it first
    - from: lv4
      to: lv7
      action: set
      requires: {casserole: zone_l}
      message: no pan detected on the zone; put a pan on it first
    - from: lv4
      to: lv8
      action: set
      requires: {casserole: zone_l}
      message: no pan detected on the zone; put a pan on it first
    - from: lv4
      to: lv9
      action: set
      requires: {casserole: zone_l}
      message: no pan detected on the zone; put a pan on it first
    - from: lv4
      to: boost
      action: set
      requires: {casserole: zone_l}
      message: no pan detected on the zone; put a pan on it first
    - {from: lv5, to: lv0, action: set}
    - from: lv5
      to: lv1
      action: set
      requires: {casserole: zone_l}
      message: no pan detected on the zone; put a pan on it first
    - from: lv5
      to: lv2
      action: set
      requires: {casserole: zone_l}
      message: no pan detected on the zone; put a pan on it first
    - from: lv5
      to: lv3
      action: set
      requires: {casserole: zone_l}
      message: no pan detected on the zone; put a pan on it first
    - from: lv5
      to: lv4
      action: set
      requires: {casserole: zone_l}
      message: no pan detected on the zone; put a pan on it first
    - from: lv5
      to: lv6
      action: set
      requires: {casserole: zone_l}
      message: no pan detected on the zone; put a pan on it first
    - from: lv5
      to: lv7
      action: set
      requires: {casserole: zone_l}
      message: no pan detected on the zone; put a pan on it first
    - from: lv5
      to: lv8
      action: set
      requires: {casserole: zone_l}
      message: no pan detected on the zone; put a pan on it first
    - from: lv5
      to: lv9
      action: set
      requires: {casserole: zone_l}
      message: no pan detected on the zone; put a pan on it first
    - from: lv5
      to: boost
      action: set
      requires: {casserole: zone_l}
      message: no pan detected on the zone; put a pan on it first
    - {from: lv6, to: lv0, action: set}
    - from: lv6
      to: lv1
      action: set
      requires: {casserole: zone_l}
      message: no pan detected on the zone; put a pan on it first
    - from: lv6
      to: lv2
      action: set
      requires: {casserole: zone_l}
      message: no pan detected on the zone; put a pan on it first
    - from: lv6
      to: lv3
      action: set
      requires: {casserole: zone_l}
      message: no pan detected on the zone; put a pan on it first
    - from: lv6
      to: lv4
      action: set
      requires: {casserole: zone_l}
      message: no pan detected on the zone; put a pan on it first
    - from: lv6
      to: lv5
      action: set
      requires: {casserole: zone_l}
      message: no pan detected on the zone; put a pan on it first
    - from: lv6
      to: lv7
      action: set
      requires: {casserole: zone_l}
      message: no pan detected on the zone; put a pan on it first
    - from: lv6
      to: lv8
      action: set
      requires: {casserole: zone_l}
      message: no pan detected on the zone; put a pan on it first
    - from: lv6
      to: lv9
      action: set
      requires: {casserole: zone_l}
      message: no pan detected on the zone; put a pan on it first
    - from: lv6
      to: boost
      action: set
      requires: {casserole: zone_l}
      message: no pan detected on the zone; put a pan on it first
    - {from: lv7, to: lv0, action: set}
    - from: lv7
      to: lv1
      action: set
      requires: {casserole: zone_l}
      message: no pan detected on the zone; put a pan on it first
    - from: lv7
      to: lv2
      action: set
      requires: {casserole: zone_l}
      message: no pan detected on the zone; put a pan on it first
    - from: lv7
      to: lv3
      action: set
      requires: {casserole: zone_l}
      message: no pan detected on the zone; put a pan on it first
    - from: lv7
      to: lv4
      action: set
      requires: {casserole: zone_l}
      message: no pan detected on the zone; put a pan on it first
    - from: lv7
      to: lv5
      action: set
      requires: {casserole: zone_l}
      message: no pan detected on the zone; put a pan on it first
    - from: lv7
      to: lv6
      action: set
      requires: {casserole: zone_l}
      message: no pan detected on the zone; put a pan on it first
    - from: lv7
      to: lv8
      action: set
      requires: {casserole: zone_l}
      message: no pan detected on the zone; put a pan on it first
    - from: lv7
      to: lv9
      action: set
      requires: {casserole: zone_l}
      message: no pan detected on the zone; put a pan on it first
    - from: lv7
      to: boost
      action: set
      requires: {casserole: zone_l}
      message: no pan detected on the zone; put a pan on it first
    - {from: lv8, to: lv0, action: set}
    - from: lv8
      to: lv1
      action: set
      requires: {casserole: zone_l}
      message: no pan detected on the zone; put a pan on it first
    - from: lv8
      to: lv2
      action: set
      requires: {casserole: zone_l}
      message: no pan detected on the zone; put a pan on it first
    - from: lv8
      to: lv3
      action: set
      requires: {casserole: zone_l}
      message: no pan detected on the zone; put a pan on it first
    - from: lv8
      to: lv4
      action: set
      requires: {casserole: zone_l}
      message: no pan detected on the zone; put a pan on it first
    - from: lv8
      to: lv5
      action: set
      requires: {casserole: zone_l}
      message: no pan detected on the zone; put a pan on it first
    - from: lv8
      to: lv6
      action: set
      requires: {casserole: zone_l}
      message: no pan detected on the zone; put a pan on it first
    - from: lv8
      to: lv7
      action: set
      requires: {casserole: zone_l}
      message: no pan detected on the zone; put a pan on it first
    - from: lv8
      to: lv9
      action: set
      requires: {casserole: zone_l}
      message: no pan detected on the zone; put a pan on it first
    - from: lv8
      to: boost
      action: set
      requires: {casserole: zone_l}
      message: no pan detected on the zone; put a pan on it first
    - {from: lv9, to: lv0, action: set}
    - from: lv9
      to: lv1
      action: set
      requires: {casserole: zone_l}
      message: no pan detected on the zone; put a pan on it first
    - from: lv9
      to: lv2
      action: set
      requires: {casserole: zone_l}
      message: no pan detected on the zone; put a pan on it first
    - from: lv9
      to: lv3
      action: set
      requires: {casserole: zone_l}
      message: no pan detected on the zone; put a pan on it first
    - from: lv9
      to: lv4
      action: set
      requires: {casserole: zone_l}
      message: no pan detected on the zone; put a pan on it first
    - from: lv9
      to: lv5
      action: set
      requires: {casserole: zone_l}
      message: no pan detected on the zone; put a pan on it first
    - from: lv9
      to: lv6
      action: set
      requires: {casserole: zone_l}
      message: no pan detected on the zone; put a pan on it first
    - from: lv9
      to: lv7
      action: set
      requires: {casserole: zone_l}
      message: no pan detected on the zone; put a pan on it first
    - from: lv9
      to: lv8
      action: set
      requires: {casserole: zone_l}
      message: no pan detected on the zone; put a pan on it first
    - from: lv9
      to: boost
      action: set
      requires: {casserole: zone_l}
      message: no pan detected on the zone; put a pan on it first
    - {from: boost, to: lv0, action: set}
    - from: boost
      to: lv1
      action: set
      requires: {casserole: zone_l}
      message: no pan detected on the zone; put a pan on it first
    - from: boost
      to: lv2
      action: set
      requires: {casserole: zone_l}
      message: no pan detected on the zone; put a pan on it first
    - from: boost
      to: lv3
      action: set
      requires: {casserole: zone_l}
      message: no pan detected on the zone; put a pan on it first
    - from: boost
      to: lv4
      action: set
      requires: {casserole: zone_l}
      message: no pan detected on the zone; put a pan on it first
    - from: boost
      to: lv5
      action: set
      requires: {casserole: zone_l}
      message: no pan detected on the zone; put a pan on it first
    - from: boost
      to: lv6
      action: set
      requires: {casserole: zone_l}
      message: no pan detected on the zone; put a pan on it first
    - from: boost
      to: lv7
      action: set
      requires: {casserole: zone_l}
      message: no pan detected on the zone; put a pan on it first
    - from: boost
      to: lv8
      action: set
      requires: {casserole: zone_l}
      message: no pan detected on the zone; put a pan on it first
    - from: boost
      to: lv9
      action: set
      requires: {casserole: zone_l}
      message: no pan detected on the zone; put a pan on it first
- id: level_display_l
  name: left power level display
  kind: display
  pages: [6, 8]
  layout: {face: top, x: 0.275, y: 0.675, w: 0.07, h: 0.07}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 8}
  shows: [slider_l]
  lit: {main: 'on'}
  states: {type: display}
- id: slider_r
  name: right zone slider
  kind: slider
  pages: [6, 8, 11]
  layout: {face: top, x: 0.5, y: 0.76, w: 0.32, h: 0.07}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 8}
  states:
    type: discrete
    initial: lv0
    nodes:
    - {id: lv0, label: '0'}
    - {id: lv1, label: '1'}
    - {id: lv2, label: '2'}
    - {id: lv3, label: '3'}
    - {id: lv4, label: '4'}
    - {id: lv5, label: '5'}
    - {id: lv6, label: '6'}
    - {id: lv7, label: '7'}
    - {id: lv8, label: '8'}
    - {id: lv9, label: '9'}
    - {id: boost, label: P}
    edges:
    - from: lv0
      to: lv1
      action: set
      requires: {saucepan: zone_r}
      message: no pan detected on the zone; put a pan on it first
    - from: lv0
      to: lv2
      action: set
      requires: {saucepan: zone_r}
      message: no pan detected on the zone; put a pan on it first
    - from: lv0
      to: lv3
      action: set
      requires: {saucepan: zone_r}
      message: no pan detected on the zone; put a pan on it first
    - from: lv0
      to: lv4
      action: set
      requires: {saucepan: zone_r}
      message: no pan detected on the zone; put a pan on it first
    - from: lv0
      to: lv5
      action: set
      requires: {saucepan: zone_r}
      message: no pan detected on the zone; put a pan on it first
    - from: lv0
      to: lv6
      action: set
      requires: {saucepan: zone_r}
      message: no pan detected on the zone; put a pan on it first
    - from: lv0
      to: lv7
      action: set
      requires: {saucepan: zone_r}
      message: no pan detected on the zone; put a pan on it first
    - from: lv0
      to: lv8
      action: set
      requires: {saucepan: zone_r}
      message: no pan detected on the zone; put a pan on it first
    - from: lv0
      to: lv9
      action: set
      requires: {saucepan: zone_r}
      message: no pan detected on the zone; put a pan on it first
    - from: lv0
      to: boost
      action: set
      requires: {saucepan: zone_r}
      message: no pan detected on the zone; put a pan on it first
    - {from: lv1, to: lv0, action: set}
    - from: lv1
      to: lv2
      action: set
      requires: {saucepan: zone_r}
      message: no pan detected on the zone; put a pan on it first
    - from: lv1
      to: lv3
      action: set
      requires: {saucepan: zone_r}
      message: no pan detected on the zone; put a pan on it first
    - from: lv1
      to: lv4
      action: set
      requires: {saucepan: zone_r}
      message: no pan detected on the zone; put a pan on it first
    - from: lv1
      to: lv5
      action: set
      requires: {saucepan: zone_r}
      message: no pan detected on the zone; put a pan on it first
    - from: lv1
      to: lv6
      action: set
      requires: {saucepan: zone_r}
      message: no pan detected on the zone; put a pan on it first
    - from: lv1
      to: lv7
      action: set
      requires: {saucepan: zone_r}
      message: no pan detected on the zone; put a pan on it first
    - from: lv1
      to: lv8
      action: set
      requires: {saucepan: zone_r}
      message: no pan detected on the zone; put a pan on it first
    - from: lv1
      to: lv9
      action: set
      requires: {saucepan: zone_r}
      message: no pan detected on the zone; put a pan on it first
    - from: lv1
      to: boost
      action: set
      requires: {saucepan: zone_r}
      message: no pan detected on the zone; put a pan on it first
    - {from: lv2, to: lv0, action: set}
    - from: lv2
      to: lv1
      action: set
      requires: {saucepan: zone_r}
      message: no pan detected on the zone; put a pan on it first
    - from: lv2
      to: lv3
      action: set
      requires: {saucepan: zone_r}
      message: no pan detected on the zone; put a pan on it first
    - from: lv2
      to: lv4
      action: set
      requires: {saucepan: zone_r}
      message: no pan detected on the zone; put a pan on it first
    - from: lv2
      to: lv5
      action: set
      requires: {saucepan: zone_r}
      message: no pan detected on the zone; put a pan on it first
    - from: lv2
      to: lv6
      action: set
      requires: {saucepan: zone_r}
      message: no pan detected on the zone; put a pan on it first
    - from: lv2
      to: lv7
      action: set
      requires: {saucepan: zone_r}
      message: no pan detected on the zone; put a pan on it first
    - from: lv2
      to: lv8
      action: set
      requires: {saucepan: zone_r}
      message: no pan detected on the zone; put a pan on it first
    - from: lv2
      to: lv9
      action: set
      requires: {saucepan: zone_r}
      message: no pan detected on the zone; put a pan on it first
    - from: lv2
      to: boost
      action: set
      requires: {saucepan: zone_r}
      message: no pan detected on the zone; put a pan on it first
    - {from: lv3, to: lv0, action: set}
    - from: lv3
      to: lv1
      action: set
      requires: {saucepan: zone_r}
      message: no pan detected on the zone; put a pan on it first
    - from: lv3
      to: lv2
      action: set
      requires: {saucepan: zone_r}
      message: no pan detected on the zone; put a pan on it first
    - from: lv3
      to: lv4
      action: set
      requires: {saucepan: zone_r}
      message: no pan detected on the zone; put a pan on it first
    - from: lv3
      to: lv5
      action: set
      requires: {saucepan: zone_r}
      message: no pan detected on the zone; put a pan on it first
    - from: lv3
      to: lv6
      action: set
      requires: {saucepan: zone_r}
      message: no pan detected on the zone; put a pan on it first
    - from: lv3
      to: lv7
      action: set
      requires: {saucepan: zone_r}
      message: no pan detected on the zone; put a pan on it first
    - from: lv3
      to: lv8
      action: set
      requires: {saucepan: zone_r}
      message: no pan detected on the zone; put a pan on it first
    - from: lv3
      to: lv9
      action: set
      requires: {saucepan: zone_r}
      message: no pan detected on the zone; put a pan on it first
    - from: lv3
      to: boost
      action: set
      requires: {saucepan: zone_r}
      message: no pan detected on the zone; put a pan on it first
    - {from: lv4, to: lv0, action: set}
    - from: lv4
      to: lv1
      action: set
      requires: {saucepan: zone_r}
      message: no pan detected on the zone; put a pan on it first
    - from: lv4
      to: lv2
      action: set
      requires: {saucepan: zone_r}
      message: no pan detected on the zone; put a pan on it first
    - from: lv4
      to: lv3
      action: set
      requires: {saucepan: zone_r}
      message: no pan detected on the zone; put a pan on it first
    - from: lv4
      to: lv5
      action: set
      requires: {saucepan: zone_r}
      message: no pan detected on the zone; put a pan on it first
    - from: lv4
      to: lv6
      action: set
      requires: {saucepan: zone_r}
      message: no pan detected on the zone; put a pan on it first
    - from: lv4
      to: lv7
      action: set
      requires: {saucepan: zone_r}
      message: no pan detected on the zone; put a pan on it first
    - from: lv4
      to: lv8
      action: set
      requires: {saucepan: zone_r}
      message: no pan detected on the zone; put a pan on it first
    - from: lv4
      to: lv9
      action: set
      requires: {saucepan: zone_r}
      message: no pan detected on the zone; put a pan on it first
    - from: lv4
      to: boost
      action: set
      requires: {saucepan: zone_r}
      message: no pan detected on the zone; put a pan on it first
    - {from: lv5, to: lv0, action: set}
    - from: lv5
      to: lv1
      action: set
      requires: {saucepan: zone_r}
      message: no pan detected on the zone; put a pan on it first
    - from: lv5
      to: lv2
      action: set
      requires: {saucepan: zone_r}
      message: no pan detected on the zone; put a pan on it first
    - from: lv5
      to: lv3
      action: set
      requires: {saucepan: zone_r}
      message: no pan detected on the zone; put a pan on it first
    - from: lv5
      to: lv4
      action: set
      requires: {saucepan: zone_r}
      message: no pan detected on the zone; put a pan on it first
    - from: lv5
      to: lv6
      action: set
      requires: {saucepan: zone_r}
      message: no pan detected on the zone; put a pan on it first
    - from: lv5
      to: lv7
      action: set
      requires: {saucepan: zone_r}
      message: no pan detected on the zone; put a pan on it first
    - from: lv5
      to: lv8
      action: set
      requires: {saucepan: zone_r}
      message: no pan detected on the zone; put a pan on it first
    - from: lv5
      to: lv9
      action: set
      requires: {saucepan: zone_r}
      message: no pan detected on the zone; put a pan on it first
    - from: lv5
      to: boost
      action: set
      requires: {saucepan: zone_r}
      message: no pan detected on the zone; put a pan on it first
    - {from: lv6, to: lv0, action: set}
    - from: lv6
      to: lv1
      action: set
      requires: {saucepan: zone_r}
      message: no pan detected on the zone; put a pan on it first
    - from: lv6
      to: lv2
      action: set
      requires: {saucepan: zone_r}
      message: no pan detected on the zone; put a pan on it first
    - from: lv6
      to: lv3
      action: set
      requires: {saucepan: zone_r}
      message: no pan detected on the zone; put a pan on it first
    - from: lv6
      to: lv4
      action: set
      requires: {saucepan: zone_r}
      message: no pan detected on the zone; put a pan on it first
    - from: lv6
      to: lv5
      action: set
      requires: {saucepan: zone_r}
      message: no pan detected on the zone; put a pan on it first
    - from: lv6
      to: lv7
      action: set
      requires: {saucepan: zone_r}
      message: no pan detected on the zone; put a pan on it first
    - from: lv6
      to: lv8
      action: set
      requires: {saucepan: zone_r}
      message: no pan detected on the zone; put a pan on it first
    - from: lv6
      to: lv9
      action: set
      requires: {saucepan: zone_r}
      message: no pan detected on the zone; put a pan on it first
    - from: lv6
      to: boost
      action: set
      requires: {saucepan: zone_r}
      message: no pan detected on the zone; put a pan on it first
    - {from: lv7, to: lv0, action: set}
    - from: lv7
      to: lv1
      action: set
      requires: {saucepan: zone_r}
      message: no pan detected on the zone; put a pan on it first
    - from: lv7
      to: lv2
      action: set
      requires: {saucepan: zone_r}
      message: no pan detected on the zone; put a pan on it first
    - from: lv7
      to: lv3
      action: set
      requires: {saucepan: zone_r}
      message: no pan detected on the zone; put a pan on it first
    - from: lv7
      to: lv4
      action: set
      requires: {saucepan: zone_r}
      message: no pan detected on the zone; put a pan on it first
    - from: lv7
      to: lv5
      action: set
      requires: {saucepan: zone_r}
      message: no pan detected on the zone; put a pan on it first
    - from: lv7
      to: lv6
      action: set
      requires: {saucepan: zone_r}
      message: no pan detected on the zone; put a pan on it first
    - from: lv7
      to: lv8
      action: set
      requires: {saucepan: zone_r}
      message: no pan detected on the zone; put a pan on it first
    - from: lv7
      to: lv9
      action: set
      requires: {saucepan: zone_r}
      message: no pan detected on the zone; put a pan on it first
    - from: lv7
      to: boost
      action: set
      requires: {saucepan: zone_r}
      message: no pan detected on the zone; put a pan on it first
    - {from: lv8, to: lv0, action: set}
    - from: lv8
      to: lv1
      action: set
      requires: {saucepan: zone_r}
      message: no pan detected on the zone; put a pan on it first
    - from: lv8
      to: lv2
      action: set
      requires: {saucepan: zone_r}
      message: no pan detected on the zone; put a pan on it first
    - from: lv8
      to: lv3
      action: set
      requires: {saucepan: zone_r}
      message: no pan detected on the zone; put a pan on it first
    - from: lv8
      to: lv4
      action: set
      requires: {saucepan: zone_r}
      message: no pan detected on the zone; put a pan on it first
    - from: lv8
      to: lv5
      action: set
      requires: {saucepan: zone_r}
      message: no pan detected on the zone; put a pan on it first
    - from: lv8
      to: lv6
      action: set
      requires: {saucepan: zone_r}
      message: no pan detected on the zone; put a pan on it first
    - from: lv8
      to: lv7
      action: set
      requires: {saucepan: zone_r}
      message: no pan detected on the zone; put a pan on it first
    - from: lv8
      to: lv9
      action: set
      requires: {saucepan: zone_r}
      message: no pan detected on the zone; put a pan on it first
    - from: lv8
      to: boost
      action: set
      requires: {saucepan: zone_r}
      message: no pan detected on the zone; put a pan on it first
    - {from: lv9, to: lv0, action: set}
    - from: lv9
      to: lv1
      action: set
      requires: {saucepan: zone_r}
      message: no pan detected on the zone; put a pan on it first
    - from: lv9
      to: lv2
      action: set
      requires: {saucepan: zone_r}
      message: no pan detected on the zone; put a pan on it first
    - from: lv9
      to: lv3
      action: set
      requires: {saucepan: zone_r}
      message: no pan detected on the zone; put a pan on it first
    - from: lv9
      to: lv4
      action: set
      requires: {saucepan: zone_r}
      message: no pan detected on the zone; put a pan on it first
    - from: lv9
      to: lv5
      action: set
      requires: {saucepan: zone_r}
      message: no pan detected on the zone; put a pan on it first
    - from: lv9
      to: lv6
      action: set
      requires: {saucepan: zone_r}
      message: no pan detected on the zone; put a pan on it first
    - from: lv9
      to: lv7
      action: set
      requires: {saucepan: zone_r}
      message: no pan detected on the zone; put a pan on it first
    - from: lv9
      to: lv8
      action: set
      requires: {saucepan: zone_r}
      message: no pan detected on the zone; put a pan on it first
    - from: lv9
      to: boost
      action: set
      requires: {saucepan: zone_r}
      message: no pan detected on the zone; put a pan on it first
    - {from: boost, to: lv0, action: set}
    - from: boost
      to: lv1
      action: set
      requires: {saucepan: zone_r}
      message: no pan detected on the zone; put a pan on it first
    - from: boost
      to: lv2
      action: set
      requires: {saucepan: zone_r}
      message: no pan detected on the zone; put a pan on it first
    - from: boost
      to: lv3
      action: set
      requires: {saucepan: zone_r}
      message: no pan detected on the zone; put a pan on it first
    - from: boost
      to: lv4
      action: set
      requires: {saucepan: zone_r}
      message: no pan detected on the zone; put a pan on it first
    - from: boost
      to: lv5
      action: set
      requires: {saucepan: zone_r}
      message: no pan detected on the zone; put a pan on it first
    - from: boost
      to: lv6
      action: set
      requires: {saucepan: zone_r}
      message: no pan detected on the zone; put a pan on it first
    - from: boost
      to: lv7
      action: set
      requires: {saucepan: zone_r}
      message: no pan detected on the zone; put a pan on it first
    - from: boost
      to: lv8
      action: set
      requires: {saucepan: zone_r}
      message: no pan detected on the zone; put a pan on it first
    - from: boost
      to: lv9
      action: set
      requires: {saucepan: zone_r}
      message: no pan detected on the zone; put a pan on it first
- id: level_display_r
  name: right power level display
  kind: display
  pages: [6, 9]
  layout: {face: top, x: 0.625, y: 0.675, w: 0.07, h: 0.07}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 9}
  shows: [slider_r]
  lit: {main: 'on'}
  states: {type: display}
- id: timer
  name: switch-off timer key
  kind: button
  pages: [6, 9, 11]
  layout: {face: top, x: 0.5, y: 0.86, w: 0.07, h: 0.1}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 9}
  states:
    type: discrete
    initial: 'off'
    nodes:
    - {id: 'off', label: 'off', value: 0}
    - {id: t5, label: 5min, value: 5}
    - {id: t10, label: 10min, value: 10}
    - {id: t15, label: 15min, value: 15}
    - {id: t30, label: 30min, value: 30}
    - {id: t60, label: 60min, value: 60}
    edges:
    - from: 'off'
      to: 'off'
      action: press
      when: {status: finished}
      effects:
        set: {status: idle}
    - {from: 'off', to: t5, action: press}
    - {from: t5, to: t10, action: press}
    - {from: t10, to: t15, action: press}
    - {from: t15, to: t30, action: press}
    - {from: t30, to: t60, action: press}
    - {from: t60, to: 'off', action: press}
    unit: min
- id: lock_key
  name: key lock
  kind: button
  pages: [6, 10]
  layout: {face: top, x: 0.88, y: 0.86, w: 0.07, h: 0.1}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 10}
  states:
    type: momentary
    edges:
    - action: hold
      duration: 3s
      when: {child_lock: 'off'}
      requires: {main: 'off'}
      message: switch the hob off before locking it
      effects:
        set: {child_lock: 'on'}
    - action: hold
      duration: 3s
      when: {child_lock: 'on'}
      effects:
        set: {child_lock: 'off'}
variables:
- id: child_lock
  name: childproof lock
  type: enum
  values: ['off', 'on']
  initial: 'off'
  provenance: {status: verified, by: mage-library}
- id: status
  name: status
  type: enum
  values: [idle, running, finished]
  initial: idle
  provenance: {status: verified, by: mage-library}
logic:
  rules:
  - id: no_pan_switches_off_l
    when:
      casserole: {not: zone_l}
      slider_l: {not: lv0}
    set: {slider_l: lv0}
    provenance: {status: verified, by: mage-library}
  - id: no_pan_switches_off_r
    when:
      saucepan: {not: zone_r}
      slider_r: {not: lv0}
    set: {slider_r: lv0}
    provenance: {status: verified, by: mage-library}
  - id: timer_starts_countdown
    when:
      timer: {not: 'off'}
      status: [idle, finished]
    set: {status: running}
    provenance: {status: verified, by: mage-library}
  - id: timer_cancelled
    when: {timer: 'off', status: running}
    set: {status: idle}
    provenance: {status: verified, by: mage-library}
  program:
    status: status
    duration: {part: timer}
    on_finish:
      set: {status: finished, timer: 'off', slider_l: lv0, slider_r: lv0}
  interlocks:
  - id: main_off_blocks_keys
    when: {main: 'off'}
    blocks:
      parts: [slider_l, slider_r, timer]
    message: the hob is off; touch the main switch first
    provenance: {status: verified, by: mage-library}
  - id: childproof_lock
    when: {child_lock: 'on'}
    blocks:
      all_except: [lock_key]
    message: the childproof lock is on; hold the lock key to release it
    provenance: {status: verified, by: mage-library}
objects:
- id: casserole
  name: casserole dish
  initial: counter
  locations: [counter, zone_l]
- id: saucepan
  name: saucepan
  initial: counter
  locations: [counter, zone_r]
locations:
- {id: counter, name: counter}
- {id: zone_l, name: left cooking zone}
- {id: zone_r, name: right cooking zone}
appearance:
  shape: slab
  size: [0.38, 0.52, 0.057]
  color: '#1c1d21'
  panel: front
  zones:
    l: [0.27, 0.42]
    r: [0.73, 0.42]
