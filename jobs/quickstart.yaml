# A first job: the white furnace and the standard object, both of Red Dirt,
# and four reports: energy and the BRDF views of both materials, stability,
# and convergence of the furnace (against its analytic answer). Under a minute on 2 cores from a
# cold cache; open <results>/quickstart/latest/report.html.
job: quickstart
seed: 1
materials:
  - id: "0221"                 # Red Dirt
    resolution: 20x20x40
  - id: "0901"                 # Gloss Paint on Metal, for the reports: a narrow lobe, its B table finer (resolution is per channel)
    resolution: {R: 24x24x48, G: 24x24x48, B: 32x32x64}
scenes:
  - scene: ../configs/scenes/furnace.yaml
    spp: 16
    sampling: mis
    max_depth: 3
    tile: 32
  - scene: ../configs/scenes/standard-object.yaml
    spp: 32
    sampling: mis
    max_depth: 4
reports:
  - energy
  - stability
  - brdf
  - kind: convergence
    scenes: [furnace]
    max_spp: 32
