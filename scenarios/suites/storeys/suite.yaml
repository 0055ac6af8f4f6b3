name: gen-s0-2f
generator: harnessvln-generate-1
seed: 0
houses: 12
storeys: 2
episodes:
- id: gen-s0-2f-h000-objnav-bed
  file: gen-s0-2f-h000-objnav-bed.yaml
  family: objectnav
  task_kind: objectnav
  geodesic_m: 15.21
  lookalikes:
  - sofa
  floors:
  - 0
  - 1
- id: gen-s0-2f-h000-ovon-television
  file: gen-s0-2f-h000-ovon-television.yaml
  family: ovon
  task_kind: objectnav
  geodesic_m: 6.1
  lookalikes:
  - mirror
  floors:
  - 0
  - 0
- id: gen-s0-2f-h000-r2r
  file: gen-s0-2f-h000-r2r.yaml
  family: r2r
  task_kind: instruction
  geodesic_m: 21.38
  floors:
  - 0
  - 1
- id: gen-s0-2f-h000-rxr
  file: gen-s0-2f-h000-rxr.yaml
  family: rxr
  task_kind: instruction
  geodesic_m: 4.45
  floors:
  - 0
  - 0
- id: gen-s0-2f-h001-objnav-tv
  file: gen-s0-2f-h001-objnav-tv.yaml
  family: objectnav
  task_kind: objectnav
  geodesic_m: 6.55
  lookalikes:
  - mirror
  floors:
  - 0
  - 0
- id: gen-s0-2f-h001-ovon-office-chair
  file: gen-s0-2f-h001-ovon-office-chair.yaml
  family: ovon
  task_kind: objectnav
  geodesic_m: 22.09
  lookalikes:
  - sofa
  floors:
  - 1
  - 0
- id: gen-s0-2f-h001-r2r
  file: gen-s0-2f-h001-r2r.yaml
  family: r2r
  task_kind: instruction
  geodesic_m: 9.93
  floors:
  - 1
  - 1
- id: gen-s0-2f-h001-rxr
  file: gen-s0-2f-h001-rxr.yaml
  family: rxr
  task_kind: instruction
  geodesic_m: 18.43
  floors:
  - 1
  - 0
- id: gen-s0-2f-h002-objnav-toilet
  file: gen-s0-2f-h002-objnav-toilet.yaml
  family: objectnav
  task_kind: objectnav
  geodesic_m: 19.71
  lookalikes:
  - sink
  floors:
  - 0
  - 1
- id: gen-s0-2f-h002-ovon-mirror
  file: gen-s0-2f-h002-ovon-mirror.yaml
  family: ovon
  task_kind: objectnav
  geodesic_m: 5.33
  floors:
  - 1
  - 1
- id: gen-s0-2f-h002-r2r
  file: gen-s0-2f-h002-r2r.yaml
  family: r2r
  task_kind: instruction
  geodesic_m: 18.88
  floors:
  - 1
  - 0
- id: gen-s0-2f-h002-rxr
  file: gen-s0-2f-h002-rxr.yaml
  family: rxr
  task_kind: instruction
  geodesic_m: 8.91
  floors:
  - 0
  - 0
- id: gen-s0-2f-h003-objnav-plant
  file: gen-s0-2f-h003-objnav-plant.yaml
  family: objectnav
  task_kind: objectnav
  geodesic_m: 6.0
  lookalikes:
  - lamp
  floors:
  - 0
  - 0
- id: gen-s0-2f-h003-ovon-toilet-bowl
  file: gen-s0-2f-h003-ovon-toilet-bowl.yaml
  family: ovon
  task_kind: objectnav
  geodesic_m: 17.11
  lookalikes:
  - sink
  - bathtub
  floors:
  - 0
  - 1
- id: gen-s0-2f-h003-r2r
  file: gen-s0-2f-h003-r2r.yaml
  family: r2r
  task_kind: instruction
  geodesic_m: 9.55
  floors:
  - 1
  - 1
- id: gen-s0-2f-h003-rxr
  file: gen-s0-2f-h003-rxr.yaml
  family: rxr
  task_kind: instruction
  geodesic_m: 21.45
  floors:
  - 0
  - 1
- id: gen-s0-2f-h004-objnav-bed
  file: gen-s0-2f-h004-objnav-bed.yaml
  family: objectnav
  task_kind: objectnav
  geodesic_m: 25.98
  lookalikes:
  - sofa
  floors:
  - 0
  - 1
- id: gen-s0-2f-h004-ovon-floor-lamp
  file: gen-s0-2f-h004-ovon-floor-lamp.yaml
  family: ovon
  task_kind: objectnav
  geodesic_m: 2.01
  lookalikes:
  - plant
  floors:
  - 1
  - 1
- id: gen-s0-2f-h004-r2r
  file: gen-s0-2f-h004-r2r.yaml
  family: r2r
  task_kind: instruction
  geodesic_m: 20.05
  floors:
  - 0
  - 1
- id: gen-s0-2f-h004-rxr
  file: gen-s0-2f-h004-rxr.yaml
  family: rxr
  task_kind: instruction
  geodesic_m: 8.52
  floors:
  - 1
  - 1
- id: gen-s0-2f-h005-objnav-toilet
  file: gen-s0-2f-h005-objnav-toilet.yaml
  family: objectnav
  task_kind: objectnav
  geodesic_m: 6.47
  lookalikes:
  - sink
  floors:
  - 1
  - 1
- id: gen-s0-2f-h005-ovon-refrigerator
  file: gen-s0-2f-h005-ovon-refrigerator.yaml
  family: ovon
  task_kind: objectnav
  geodesic_m: 15.12
  lookalikes:
  - cabinet
  floors:
  - 1
  - 0
- id: gen-s0-2f-h005-r2r
  file: gen-s0-2f-h005-r2r.yaml
  family: r2r
  task_kind: instruction
  geodesic_m: 11.17
  floors:
  - 0
  - 0
- id: gen-s0-2f-h005-rxr
  file: gen-s0-2f-h005-rxr.yaml
  family: rxr
  task_kind: instruction
  geodesic_m: 20.53
  floors:
  - 0
  - 1
- id: gen-s0-2f-h006-objnav-plant
  file: gen-s0-2f-h006-objnav-plant.yaml
  family: objectnav
  task_kind: objectnav
  geodesic_m: 15.48
  lookalikes:
  - lamp
  floors:
  - 0
  - 1
- id: gen-s0-2f-h006-ovon-easy-chair
  file: gen-s0-2f-h006-ovon-easy-chair.yaml
  family: ovon
  task_kind: objectnav
  geodesic_m: 11.71
  lookalikes:
  - chair
  - sofa
  floors:
  - 0
  - 0
- id: gen-s0-2f-h006-r2r
  file: gen-s0-2f-h006-r2r.yaml
  family: r2r
  task_kind: instruction
  geodesic_m: 22.14
  floors:
  - 0
  - 1
- id: gen-s0-2f-h006-rxr
  file: gen-s0-2f-h006-rxr.yaml
  family: rxr
  task_kind: instruction
  geodesic_m: 10.35
  floors:
  - 1
  - 1
- id: gen-s0-2f-h007-objnav-plant
  file: gen-s0-2f-h007-objnav-plant.yaml
  family: objectnav
  task_kind: objectnav
  geodesic_m: 6.35
  lookalikes:
  - lamp
  floors:
  - 0
  - 0
- id: gen-s0-2f-h007-ovon-coffee-table
  file: gen-s0-2f-h007-ovon-coffee-table.yaml
  family: ovon
  task_kind: objectnav
  geodesic_m: 20.15
  lookalikes:
  - counter
  - stool
  floors:
  - 1
  - 0
- id: gen-s0-2f-h007-r2r
  file: gen-s0-2f-h007-r2r.yaml
  family: r2r
  task_kind: instruction
  geodesic_m: 8.11
  floors:
  - 0
  - 0
- id: gen-s0-2f-h007-rxr
  file: gen-s0-2f-h007-rxr.yaml
  family: rxr
  task_kind: instruction
  geodesic_m: 21.57
  floors:
  - 0
  - 1
- id: gen-s0-2f-h008-objnav-sofa
  file: gen-s0-2f-h008-objnav-sofa.yaml
  family: objectnav
  task_kind: objectnav
  geodesic_m: 22.34
  lookalikes:
  - armchair
  - bed
  floors:
  - 1
  - 0
- id: gen-s0-2f-h008-ovon-refrigerator
  file: gen-s0-2f-h008-ovon-refrigerator.yaml
  family: ovon
  task_kind: objectnav
  geodesic_m: 5.84
  lookalikes:
  - cabinet
  floors:
  - 0
  - 0
- id: gen-s0-2f-h008-r2r
  file: gen-s0-2f-h008-r2r.yaml
  family: r2r
  task_kind: instruction
  geodesic_m: 20.21
  floors:
  - 1
  - 0
- id: gen-s0-2f-h008-rxr
  file: gen-s0-2f-h008-rxr.yaml
  family: rxr
  task_kind: instruction
  geodesic_m: 6.39
  floors:
  - 0
  - 0
- id: gen-s0-2f-h009-objnav-tv
  file: gen-s0-2f-h009-objnav-tv.yaml
  family: objectnav
  task_kind: objectnav
  geodesic_m: 9.92
  floors:
  - 0
  - 0
- id: gen-s0-2f-h009-ovon-dining-table
  file: gen-s0-2f-h009-ovon-dining-table.yaml
  family: ovon
  task_kind: objectnav
  geodesic_m: 19.79
  lookalikes:
  - counter
  - stool
  floors:
  - 1
  - 0
- id: gen-s0-2f-h009-r2r
  file: gen-s0-2f-h009-r2r.yaml
  family: r2r
  task_kind: instruction
  geodesic_m: 4.81
  floors:
  - 0
  - 0
- id: gen-s0-2f-h009-rxr
  file: gen-s0-2f-h009-rxr.yaml
  family: rxr
  task_kind: instruction
  geodesic_m: 18.77
  floors:
  - 1
  - 0
- id: gen-s0-2f-h010-objnav-bed
  file: gen-s0-2f-h010-objnav-bed.yaml
  family: objectnav
  task_kind: objectnav
  geodesic_m: 19.1
  lookalikes:
  - sofa
  floors:
  - 0
  - 1
- id: gen-s0-2f-h010-ovon-bar-stool
  file: gen-s0-2f-h010-ovon-bar-stool.yaml
  family: ovon
  task_kind: objectnav
  geodesic_m: 4.08
  lookalikes:
  - chair
  floors:
  - 0
  - 0
- id: gen-s0-2f-h010-r2r
  file: gen-s0-2f-h010-r2r.yaml
  family: r2r
  task_kind: instruction
  geodesic_m: 20.94
  floors:
  - 0
  - 1
- id: gen-s0-2f-h010-rxr
  file: gen-s0-2f-h010-rxr.yaml
  family: rxr
  task_kind: instruction
  geodesic_m: 5.38
  floors:
  - 0
  - 0
- id: gen-s0-2f-h011-objnav-bed
  file: gen-s0-2f-h011-objnav-bed.yaml
  family: objectnav
  task_kind: objectnav
  geodesic_m: 4.25
  lookalikes:
  - sofa
  floors:
  - 1
  - 1
- id: gen-s0-2f-h011-ovon-easy-chair
  file: gen-s0-2f-h011-ovon-easy-chair.yaml
  family: ovon
  task_kind: objectnav
  geodesic_m: 22.25
  lookalikes:
  - chair
  - sofa
  floors:
  - 1
  - 0
- id: gen-s0-2f-h011-r2r
  file: gen-s0-2f-h011-r2r.yaml
  family: r2r
  task_kind: instruction
  geodesic_m: 9.83
  floors:
  - 1
  - 1
- id: gen-s0-2f-h011-rxr
  file: gen-s0-2f-h011-rxr.yaml
  family: rxr
  task_kind: instruction
  geodesic_m: 19.64
  floors:
  - 1
  - 0
