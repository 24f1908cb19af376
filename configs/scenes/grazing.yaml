# Grazing angles: a 200 x 200 plane of Weathered Concrete seen from 1 unit above it, 95 units
# from its centre, looking at the centre (0.6 deg below the horizon: the view meets the plane at
# ~89.4 deg from its normal there, and nearer grazing beyond). The sun stands 85 deg from the
# normal straight ahead, so the plane's forward-scattering peak faces the camera. No sky: above
# the plane's far edge only the sun's disc (5 deg up, straight ahead) shows; the rest is black.
camera: {position: [0, -95, 1], look_at: [0, 0, 0], up: [0, 0, 1], fov_deg: 40}
image: {width: 640, height: 320}
lights:
  # direction toward the sun: [0, sin 85 deg, cos 85 deg]; irradiance on a surface facing it.
  - {type: sun, direction: [0, 0.996195, 0.087156], irradiance: [1, 1, 1]}
objects:
  - type: quad
    corner: [-100, -100, 0]
    edge_u: [200, 0, 0]
    edge_v: [0, 200, 0]
    material: "0502"
