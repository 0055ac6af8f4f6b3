name: gen-s0-furnished
generator: harnessvln-generate-1
seed: 0
houses: 25
episodes:
- id: gen-s0-h000-objnav-plant
  file: gen-s0-h000-objnav-plant.yaml
  family: objectnav
  task_kind: objectnav
  geodesic_m: 4.57
  lookalikes:
  - lamp
- id: gen-s0-h000-ovon-bar-stool
  file: gen-s0-h000-ovon-bar-stool.yaml
  family: ovon
  task_kind: objectnav
  geodesic_m: 4.14
  lookalikes:
  - chair
  - table
- id: gen-s0-h000-r2r
  file: gen-s0-h000-r2r.yaml
  family: r2r
  task_kind: instruction
  geodesic_m: 3.83
- id: gen-s0-h000-rxr
  file: gen-s0-h000-rxr.yaml
  family: rxr
  task_kind: instruction
  geodesic_m: 5.45
- id: gen-s0-h001-objnav-chair
  file: gen-s0-h001-objnav-chair.yaml
  family: objectnav
  task_kind: objectnav
  geodesic_m: 4.67
  lookalikes:
  - stool
  - sofa
- id: gen-s0-h001-ovon-bar-stool
  file: gen-s0-h001-ovon-bar-stool.yaml
  family: ovon
  task_kind: objectnav
  geodesic_m: 4.04
  lookalikes:
  - chair
  - table
- id: gen-s0-h001-r2r
  file: gen-s0-h001-r2r.yaml
  family: r2r
  task_kind: instruction
  geodesic_m: 3.98
- id: gen-s0-h001-rxr
  file: gen-s0-h001-rxr.yaml
  family: rxr
  task_kind: instruction
  geodesic_m: 5.62
- id: gen-s0-h002-objnav-chair
  file: gen-s0-h002-objnav-chair.yaml
  family: objectnav
  task_kind: objectnav
  geodesic_m: 4.56
  lookalikes:
  - armchair
  - stool
  - sofa
- id: gen-s0-h002-ovon-bookshelf
  file: gen-s0-h002-ovon-bookshelf.yaml
  family: ovon
  task_kind: objectnav
  geodesic_m: 6.14
  lookalikes:
  - cabinet
- id: gen-s0-h002-r2r
  file: gen-s0-h002-r2r.yaml
  family: r2r
  task_kind: instruction
  geodesic_m: 4.07
- id: gen-s0-h002-rxr
  file: gen-s0-h002-rxr.yaml
  family: rxr
  task_kind: instruction
  geodesic_m: 6.04
- id: gen-s0-h003-objnav-sofa
  file: gen-s0-h003-objnav-sofa.yaml
  family: objectnav
  task_kind: objectnav
  geodesic_m: 5.49
  lookalikes:
  - armchair
- id: gen-s0-h003-ovon-fridge
  file: gen-s0-h003-ovon-fridge.yaml
  family: ovon
  task_kind: objectnav
  geodesic_m: 4.65
- id: gen-s0-h003-r2r
  file: gen-s0-h003-r2r.yaml
  family: r2r
  task_kind: instruction
  geodesic_m: 4.64
- id: gen-s0-h003-rxr
  file: gen-s0-h003-rxr.yaml
  family: rxr
  task_kind: instruction
  geodesic_m: 6.35
- id: gen-s0-h004-objnav-chair
  file: gen-s0-h004-objnav-chair.yaml
  family: objectnav
  task_kind: objectnav
  geodesic_m: 5.17
  lookalikes:
  - armchair
  - sofa
- id: gen-s0-h004-ovon-loveseat
  file: gen-s0-h004-ovon-loveseat.yaml
  family: ovon
  task_kind: objectnav
  geodesic_m: 5.89
  lookalikes:
  - armchair
  - bed
- id: gen-s0-h004-r2r
  file: gen-s0-h004-r2r.yaml
  family: r2r
  task_kind: instruction
  geodesic_m: 4.11
- id: gen-s0-h004-rxr
  file: gen-s0-h004-rxr.yaml
  family: rxr
  task_kind: instruction
  geodesic_m: 5.17
- id: gen-s0-h005-objnav-sofa
  file: gen-s0-h005-objnav-sofa.yaml
  family: objectnav
  task_kind: objectnav
  geodesic_m: 6.93
  lookalikes:
  - armchair
  - bed
- id: gen-s0-h005-ovon-coffee-table
  file: gen-s0-h005-ovon-coffee-table.yaml
  family: ovon
  task_kind: objectnav
  geodesic_m: 5.95
  lookalikes:
  - counter
- id: gen-s0-h005-r2r
  file: gen-s0-h005-r2r.yaml
  family: r2r
  task_kind: instruction
  geodesic_m: 5.29
- id: gen-s0-h005-rxr
  file: gen-s0-h005-rxr.yaml
  family: rxr
  task_kind: instruction
  geodesic_m: 6.23
- id: gen-s0-h006-objnav-plant
  file: gen-s0-h006-objnav-plant.yaml
  family: objectnav
  task_kind: objectnav
  geodesic_m: 4.81
  lookalikes:
  - lamp
- id: gen-s0-h006-ovon-easy-chair
  file: gen-s0-h006-ovon-easy-chair.yaml
  family: ovon
  task_kind: objectnav
  geodesic_m: 4.78
  lookalikes:
  - chair
  - sofa
- id: gen-s0-h006-r2r
  file: gen-s0-h006-r2r.yaml
  family: r2r
  task_kind: instruction
  geodesic_m: 4.26
- id: gen-s0-h006-rxr
  file: gen-s0-h006-rxr.yaml
  family: rxr
  task_kind: instruction
  geodesic_m: 6.18
- id: gen-s0-h007-objnav-bed
  file: gen-s0-h007-objnav-bed.yaml
  family: objectnav
  task_kind: objectnav
  geodesic_m: 8.0
  lookalikes:
  - sofa
- id: gen-s0-h007-ovon-refrigerator
  file: gen-s0-h007-ovon-refrigerator.yaml
  family: ovon
  task_kind: objectnav
  geodesic_m: 5.18
- id: gen-s0-h007-r2r
  file: gen-s0-h007-r2r.yaml
  family: r2r
  task_kind: instruction
  geodesic_m: 5.44
- id: gen-s0-h007-rxr
  file: gen-s0-h007-rxr.yaml
  family: rxr
  task_kind: instruction
  geodesic_m: 7.66
- id: gen-s0-h008-objnav-sofa
  file: gen-s0-h008-objnav-sofa.yaml
  family: objectnav
  task_kind: objectnav
  geodesic_m: 4.65
  lookalikes:
  - armchair
  - bed
- id: gen-s0-h008-ovon-easy-chair
  file: gen-s0-h008-ovon-easy-chair.yaml
  family: ovon
  task_kind: objectnav
  geodesic_m: 4.29
  lookalikes:
  - sofa
- id: gen-s0-h008-r2r
  file: gen-s0-h008-r2r.yaml
  family: r2r
  task_kind: instruction
  geodesic_m: 5.89
- id: gen-s0-h008-rxr
  file: gen-s0-h008-rxr.yaml
  family: rxr
  task_kind: instruction
  geodesic_m: 5.79
- id: gen-s0-h009-objnav-tv
  file: gen-s0-h009-objnav-tv.yaml
  family: objectnav
  task_kind: objectnav
  geodesic_m: 6.1
  lookalikes:
  - mirror
- id: gen-s0-h009-ovon-recliner
  file: gen-s0-h009-ovon-recliner.yaml
  family: ovon
  task_kind: objectnav
  geodesic_m: 4.6
  lookalikes:
  - chair
  - sofa
- id: gen-s0-h009-r2r
  file: gen-s0-h009-r2r.yaml
  family: r2r
  task_kind: instruction
  geodesic_m: 7.3
- id: gen-s0-h009-rxr
  file: gen-s0-h009-rxr.yaml
  family: rxr
  task_kind: instruction
  geodesic_m: 7.95
- id: gen-s0-h010-objnav-sofa
  file: gen-s0-h010-objnav-sofa.yaml
  family: objectnav
  task_kind: objectnav
  geodesic_m: 4.73
  lookalikes:
  - armchair
  - bed
- id: gen-s0-h010-ovon-wardrobe
  file: gen-s0-h010-ovon-wardrobe.yaml
  family: ovon
  task_kind: objectnav
  geodesic_m: 5.23
  lookalikes:
  - shelf
- id: gen-s0-h010-r2r
  file: gen-s0-h010-r2r.yaml
  family: r2r
  task_kind: instruction
  geodesic_m: 5.32
- id: gen-s0-h010-rxr
  file: gen-s0-h010-rxr.yaml
  family: rxr
  task_kind: instruction
  geodesic_m: 6.16
- id: gen-s0-h011-objnav-bed
  file: gen-s0-h011-objnav-bed.yaml
  family: objectnav
  task_kind: objectnav
  geodesic_m: 6.02
  lookalikes:
  - sofa
- id: gen-s0-h011-ovon-loveseat
  file: gen-s0-h011-ovon-loveseat.yaml
  family: ovon
  task_kind: objectnav
  geodesic_m: 4.63
  lookalikes:
  - armchair
  - bed
- id: gen-s0-h011-r2r
  file: gen-s0-h011-r2r.yaml
  family: r2r
  task_kind: instruction
  geodesic_m: 3.83
- id: gen-s0-h011-rxr
  file: gen-s0-h011-rxr.yaml
  family: rxr
  task_kind: instruction
  geodesic_m: 6.59
- id: gen-s0-h012-objnav-chair
  file: gen-s0-h012-objnav-chair.yaml
  family: objectnav
  task_kind: objectnav
  geodesic_m: 6.39
  lookalikes:
  - armchair
  - sofa
- id: gen-s0-h012-ovon-couch
  file: gen-s0-h012-ovon-couch.yaml
  family: ovon
  task_kind: objectnav
  geodesic_m: 4.73
  lookalikes:
  - armchair
- id: gen-s0-h012-r2r
  file: gen-s0-h012-r2r.yaml
  family: r2r
  task_kind: instruction
  geodesic_m: 4.5
- id: gen-s0-h012-rxr
  file: gen-s0-h012-rxr.yaml
  family: rxr
  task_kind: instruction
  geodesic_m: 6.65
- id: gen-s0-h013-objnav-sofa
  file: gen-s0-h013-objnav-sofa.yaml
  family: objectnav
  task_kind: objectnav
  geodesic_m: 6.61
  lookalikes:
  - armchair
- id: gen-s0-h013-ovon-easy-chair
  file: gen-s0-h013-ovon-easy-chair.yaml
  family: ovon
  task_kind: objectnav
  geodesic_m: 5.23
  lookalikes:
  - chair
  - sofa
- id: gen-s0-h013-r2r
  file: gen-s0-h013-r2r.yaml
  family: r2r
  task_kind: instruction
  geodesic_m: 4.01
- id: gen-s0-h013-rxr
  file: gen-s0-h013-rxr.yaml
  family: rxr
  task_kind: instruction
  geodesic_m: 5.99
- id: gen-s0-h014-objnav-tv
  file: gen-s0-h014-objnav-tv.yaml
  family: objectnav
  task_kind: objectnav
  geodesic_m: 6.29
- id: gen-s0-h014-ovon-television
  file: gen-s0-h014-ovon-television.yaml
  family: ovon
  task_kind: objectnav
  geodesic_m: 5.38
- id: gen-s0-h014-r2r
  file: gen-s0-h014-r2r.yaml
  family: r2r
  task_kind: instruction
  geodesic_m: 6.95
- id: gen-s0-h014-rxr
  file: gen-s0-h014-rxr.yaml
  family: rxr
  task_kind: instruction
  geodesic_m: 8.85
- id: gen-s0-h015-objnav-chair
  file: gen-s0-h015-objnav-chair.yaml
  family: objectnav
  task_kind: objectnav
  geodesic_m: 5.0
  lookalikes:
  - armchair
  - sofa
- id: gen-s0-h015-ovon-easy-chair
  file: gen-s0-h015-ovon-easy-chair.yaml
  family: ovon
  task_kind: objectnav
  geodesic_m: 6.05
  lookalikes:
  - chair
  - sofa
- id: gen-s0-h015-r2r
  file: gen-s0-h015-r2r.yaml
  family: r2r
  task_kind: instruction
  geodesic_m: 4.92
- id: gen-s0-h015-rxr
  file: gen-s0-h015-rxr.yaml
  family: rxr
  task_kind: instruction
  geodesic_m: 9.34
- id: gen-s0-h016-objnav-chair
  file: gen-s0-h016-objnav-chair.yaml
  family: objectnav
  task_kind: objectnav
  geodesic_m: 6.95
  lookalikes:
  - armchair
  - sofa
- id: gen-s0-h016-ovon-office-chair
  file: gen-s0-h016-ovon-office-chair.yaml
  family: ovon
  task_kind: objectnav
  geodesic_m: 4.42
  lookalikes:
  - armchair
  - sofa
- id: gen-s0-h016-r2r
  file: gen-s0-h016-r2r.yaml
  family: r2r
  task_kind: instruction
  geodesic_m: 6.63
- id: gen-s0-h016-rxr
  file: gen-s0-h016-rxr.yaml
  family: rxr
  task_kind: instruction
  geodesic_m: 8.22
- id: gen-s0-h017-objnav-bed
  file: gen-s0-h017-objnav-bed.yaml
  family: objectnav
  task_kind: objectnav
  geodesic_m: 6.76
  lookalikes:
  - sofa
- id: gen-s0-h017-ovon-floor-lamp
  file: gen-s0-h017-ovon-floor-lamp.yaml
  family: ovon
  task_kind: objectnav
  geodesic_m: 4.93
  lookalikes:
  - plant
- id: gen-s0-h017-r2r
  file: gen-s0-h017-r2r.yaml
  family: r2r
  task_kind: instruction
  geodesic_m: 4.05
- id: gen-s0-h017-rxr
  file: gen-s0-h017-rxr.yaml
  family: rxr
  task_kind: instruction
  geodesic_m: 4.69
- id: gen-s0-h018-objnav-plant
  file: gen-s0-h018-objnav-plant.yaml
  family: objectnav
  task_kind: objectnav
  geodesic_m: 6.57
  lookalikes:
  - lamp
- id: gen-s0-h018-ovon-office-chair
  file: gen-s0-h018-ovon-office-chair.yaml
  family: ovon
  task_kind: objectnav
  geodesic_m: 5.06
  lookalikes:
  - sofa
- id: gen-s0-h018-r2r
  file: gen-s0-h018-r2r.yaml
  family: r2r
  task_kind: instruction
  geodesic_m: 5.35
- id: gen-s0-h018-rxr
  file: gen-s0-h018-rxr.yaml
  family: rxr
  task_kind: instruction
  geodesic_m: 5.09
- id: gen-s0-h019-objnav-sofa
  file: gen-s0-h019-objnav-sofa.yaml
  family: objectnav
  task_kind: objectnav
  geodesic_m: 5.26
  lookalikes:
  - armchair
  - bed
- id: gen-s0-h019-ovon-wardrobe
  file: gen-s0-h019-ovon-wardrobe.yaml
  family: ovon
  task_kind: objectnav
  geodesic_m: 4.14
  lookalikes:
  - shelf
  - refrigerator
  - counter
- id: gen-s0-h019-r2r
  file: gen-s0-h019-r2r.yaml
  family: r2r
  task_kind: instruction
  geodesic_m: 4.54
- id: gen-s0-h019-rxr
  file: gen-s0-h019-rxr.yaml
  family: rxr
  task_kind: instruction
  geodesic_m: 7.62
- id: gen-s0-h020-objnav-plant
  file: gen-s0-h020-objnav-plant.yaml
  family: objectnav
  task_kind: objectnav
  geodesic_m: 11.3
  lookalikes:
  - lamp
- id: gen-s0-h020-ovon-kitchen-counter
  file: gen-s0-h020-ovon-kitchen-counter.yaml
  family: ovon
  task_kind: objectnav
  geodesic_m: 4.96
  lookalikes:
  - table
  - cabinet
- id: gen-s0-h020-r2r
  file: gen-s0-h020-r2r.yaml
  family: r2r
  task_kind: instruction
  geodesic_m: 10.45
- id: gen-s0-h020-rxr
  file: gen-s0-h020-rxr.yaml
  family: rxr
  task_kind: instruction
  geodesic_m: 6.46
- id: gen-s0-h021-objnav-plant
  file: gen-s0-h021-objnav-plant.yaml
  family: objectnav
  task_kind: objectnav
  geodesic_m: 8.28
  lookalikes:
  - lamp
- id: gen-s0-h021-ovon-washbasin
  file: gen-s0-h021-ovon-washbasin.yaml
  family: ovon
  task_kind: objectnav
  geodesic_m: 4.79
  lookalikes:
  - toilet
- id: gen-s0-h021-r2r
  file: gen-s0-h021-r2r.yaml
  family: r2r
  task_kind: instruction
  geodesic_m: 6.56
- id: gen-s0-h021-rxr
  file: gen-s0-h021-rxr.yaml
  family: rxr
  task_kind: instruction
  geodesic_m: 16.78
- id: gen-s0-h022-objnav-tv
  file: gen-s0-h022-objnav-tv.yaml
  family: objectnav
  task_kind: objectnav
  geodesic_m: 4.01
  lookalikes:
  - mirror
- id: gen-s0-h022-ovon-kitchen-counter
  file: gen-s0-h022-ovon-kitchen-counter.yaml
  family: ovon
  task_kind: objectnav
  geodesic_m: 5.61
- id: gen-s0-h022-r2r
  file: gen-s0-h022-r2r.yaml
  family: r2r
  task_kind: instruction
  geodesic_m: 5.41
- id: gen-s0-h022-rxr
  file: gen-s0-h022-rxr.yaml
  family: rxr
  task_kind: instruction
  geodesic_m: 5.38
- id: gen-s0-h023-objnav-plant
  file: gen-s0-h023-objnav-plant.yaml
  family: objectnav
  task_kind: objectnav
  geodesic_m: 5.86
- id: gen-s0-h023-ovon-cupboard
  file: gen-s0-h023-ovon-cupboard.yaml
  family: ovon
  task_kind: objectnav
  geodesic_m: 6.8
  lookalikes:
  - refrigerator
  - counter
- id: gen-s0-h023-r2r
  file: gen-s0-h023-r2r.yaml
  family: r2r
  task_kind: instruction
  geodesic_m: 6.48
- id: gen-s0-h023-rxr
  file: gen-s0-h023-rxr.yaml
  family: rxr
  task_kind: instruction
  geodesic_m: 8.06
- id: gen-s0-h024-objnav-tv
  file: gen-s0-h024-objnav-tv.yaml
  family: objectnav
  task_kind: objectnav
  geodesic_m: 4.69
- id: gen-s0-h024-ovon-wardrobe
  file: gen-s0-h024-ovon-wardrobe.yaml
  family: ovon
  task_kind: objectnav
  geodesic_m: 5.35
  lookalikes:
  - refrigerator
  - counter
- id: gen-s0-h024-r2r
  file: gen-s0-h024-r2r.yaml
  family: r2r
  task_kind: instruction
  geodesic_m: 5.45
- id: gen-s0-h024-rxr
  file: gen-s0-h024-rxr.yaml
  family: rxr
  task_kind: instruction
  geodesic_m: 4.92
