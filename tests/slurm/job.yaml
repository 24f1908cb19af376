# The Slurm test's job (tests/slurm/slurm_test.sh): two materials at a low
# resolution, one small scene in 48 tile groups, and the energy report.
job: slurm-test
seed: 5
materials:
  - id: "0221"
    resolution: 16x16x32
  - id: "0901"
    resolution: 16x16x32
scenes:
  - scene: scene.yaml
    spp: 3072
    sampling: mis
    max_depth: 3
    tile: 8
reports: [energy]
