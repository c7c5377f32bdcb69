# A real-size object (issue 15): a plain grey 0.80 x 0.45 x 0.55 m cabinet on the floor, seen
# from about 2 m (`--views ring`: a circle around it, no arm; docs/simulator.md).
# The "desk" is the floor here: a 4 x 4 m slab at z = 0 around the cabinet. The class is
# `box` (the shape table's cuboid class closest to a cabinet: assets/shapes.yaml).
# World frame = the arm base frame (x away from the arm, z up, metres); angles in degrees.
# Format: docs/formats.md.
#   build/bin/activemap map --scene assets/scenes/cabinet.yaml --views ring --map-every 2 --out runs/cabinet
desk:
  size: [4.0, 4.0]
  centre: [2.0, 0.0]
  height: 0.0
  thickness: 0.05
  texture: textures/cc0/rock01_512.jpg
  texture_tile: 0.5

lights:
  ambient: 0.35
  directional:
    - {direction: [0.3, 0.2, -1.0], colour: [1.0, 1.0, 0.97], intensity: 0.55}
    - {direction: [-0.4, -0.3, -0.6], colour: [0.9, 0.95, 1.0], intensity: 0.25}

camera:                     # Kinect-like RGB-D camera, full depth resolution
  width: 640
  height: 480
  fx: 525.0
  fy: 525.0
  cx: 319.5
  cy: 239.5
  near: 0.05
  far: 5.0

sensor_noise:
  enabled: true
  depth_sigma: [0.0012, 0.0019, 0.4]   # sigma(z) = a + b (z - z0)^2, m: 6 mm at 2 m
  disparity_step_px: 0.125
  baseline: 0.075
  min_range: 0.15
  max_range: 4.5
  rgb_sigma: 2.0
  seed: 1

arm:                        # the scene's arm stays at the base; the ring path is out of its reach
  urdf: robot/kinova_mico/urdf/m1n6s200_standalone.urdf
  base_pose: [0, 0, 0, 0, 0, 0]
  encoder_noise_deg: 0.03
  seed: 3

detector:
  enabled: true
  jitter_px: [2, 5]
  miss_rate: 0.05
  confusion_rate: 0.0
  score: [0.85, 0.07]
  min_pixels: 60
  seed: 7

objects:
  - {name: cabinet, class: box, shape: cuboid, position: [2.0, 0.0], yaw: 20, size: [0.80, 0.45, 0.55],
     colour: [0.55, 0.55, 0.57], mass: 30.0}
