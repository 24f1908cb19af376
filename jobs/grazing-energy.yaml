# Energy gain at grazing incidence: the energy report for the materials of
# the grazing scene, and the scene itself (a concrete plane lit and seen near
# grazing).
job: grazing-energy
seed: 1
materials:
  - id: "0502"                 # Weathered Concrete
    resolution: 40x40x80
  - id: "0801"                 # Scored Aluminum
    resolution: 40x40x80
  - id: "0901"                 # Gloss Paint on Metal
    resolution: 40x40x80
scenes:
  - scene: ../configs/scenes/grazing.yaml
    spp: 64
    sampling: mis
    max_depth: 3
reports: [energy, stability]
