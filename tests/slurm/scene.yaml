# The Slurm test's scene: Red Dirt and Gloss Paint on Metal spheres under a
# uniform environment, small enough to render in seconds, with enough 8-pixel
# tiles (8 x 6 = 48 tile groups) for every shard of 3 to have 16.
camera: {position: [0, -6, 0], look_at: [0, 0, 0], up: [0, 0, 1], fov_deg: 32}
image: {width: 64, height: 48}
lights:
  - {type: environment, radiance: [1, 1, 1]}
objects:
  - {type: sphere, center: [-1.1, 0, 0], radius: 1, material: "0221"}
  - {type: sphere, center: [1.1, 0, 0], radius: 1, material: "0901"}
