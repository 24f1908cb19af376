# How much table resolution a render needs: the white furnace of Gloss Paint
# on Metal and of Red Dirt at three resolutions and two sample counts. Every
# point shares what it can (the same tables serve both spp values).
job: resolution-sweep
seed: 1
scenes:
  - scene: ../configs/scenes/furnace.yaml
    spp: 64
    sampling: mis
    max_depth: 3
    for_each_material: ["0901", "0221"]
sweep:
  resolution: [20x20x40, 40x40x80, 80x80x160]
  spp: [16, 64]
# What resolution is enough: table and albedo errors, build time and bytes,
# and the renders' error at equal spp, with a recommendation per channel
# (albedo within 1 percent up to 85 deg); resolution: auto takes the same rule.
reports: [sweep, stability]
