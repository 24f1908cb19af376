# Every catalog material on the standard object, plus the energy report of
# every material. Tables come from the cache after the first night.
job: nightly-catalog
seed: 1
materials:
  - all: true
    resolution: 40x40x80
scenes:
  - scene: ../configs/scenes/standard-object.yaml
    for_each_material: all
    spp: 64
    sampling: mis
    max_depth: 5
    tile: 32
reports: [energy, stability, catalog, brdf]
