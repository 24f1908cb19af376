# The sampler benchmark's scene (tests/bench/sampler_compare.sh): a Gloss Paint on Metal sphere on
# a grey Lambertian ground, lit by one 1 x 1 quad light above and to the left and nothing else, so
# that with --max-depth 1 every pixel is direct light only: a smooth 4D integral (pixel, point on
# the light) where stratified samples pay most.
camera: {position: [0, -5, 2.2], look_at: [0, 0, 0.8], up: [0, 0, 1], fov_deg: 40}
image: {width: 256, height: 256}
lights:
  # edge_u x edge_v = [0, 0, -1]: emits downward.
  - {type: quad, corner: [-2, -1.5, 3], edge_u: [0, 1, 0], edge_v: [1, 0, 0], radiance: [30, 30, 30]}
objects:
  - {type: sphere, center: [0, 0, 1], radius: 1, material: "0901"}
  - type: quad  # ground, 40 x 40
    corner: [-20, -20, 0]
    edge_u: [40, 0, 0]
    edge_v: [0, 40, 0]
    material: {lambert: [0.5, 0.5, 0.5]}
