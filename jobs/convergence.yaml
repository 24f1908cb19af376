# Error against run time: the white furnace of Gloss Paint on Metal (against
# its analytic answer) and the standard object (against a 4096-spp mis
# reference, cached), each with every sampling strategy from 1 to 128 spp;
# plus the standard object rendered to a relative error of 2 percent per tile.
job: convergence
seed: 1
materials:
  - id: "0901"                 # Gloss Paint on Metal
    resolution: 40x40x80
scenes:
  - scene: ../configs/scenes/furnace.yaml
    for_each_material: ["0901"]
    spp: 16
    max_depth: 2
  - scene: ../configs/scenes/standard-object.yaml
    spp: 16
    max_depth: 4
    reference: {spp: 4096}
  - scene: ../configs/scenes/standard-object.yaml
    name: standard-object-2pc
    target_rel_error: 0.02     # each tile stops here, or at max_spp
    max_spp: 2048
    max_depth: 4
reports:
  - kind: convergence
    scenes: [furnace-0901, standard-object]
    strategies: [mis, brdf, light, cosine]
    max_spp: 128
  - stability
