# Household scene: objects along both side edges of a stone desk, 3-4 cm from the edge, and
# one mug close to the arm base; a plastic cup and a foam brick in the middle.
# World frame = the arm base frame (x away from the arm, z up, metres); angles in degrees.
# Format: docs/formats.md. Meshes: assets/models/household (LICENSE.md there).
desk:
  size: [0.6, 0.8]          # x (away from the arm) by y, m
  centre: [0.40, 0.0]       # centre of the top surface in the world, m
  height: 0.0               # the arm stands on the desk surface
  thickness: 0.03
  texture: textures/cc0/rock01_512.jpg
  texture_tile: 0.3        # m per texture repeat

lights:
  ambient: 0.35
  directional:
    - {direction: [0.3, 0.2, -1.0], colour: [1.0, 1.0, 0.97], intensity: 0.55}
    - {direction: [-0.4, -0.3, -0.6], colour: [0.9, 0.95, 1.0], intensity: 0.25}

camera:                     # Kinect-like RGB-D camera on the wrist
  width: 640
  height: 480
  fx: 525.0
  fy: 525.0
  cx: 319.5
  cy: 239.5
  near: 0.05
  far: 4.0

sensor_noise:
  enabled: true
  depth_sigma: [0.0012, 0.0019, 0.4]   # sigma(z) = a + b (z - z0)^2, m
  disparity_step_px: 0.125
  baseline: 0.075
  min_range: 0.15
  max_range: 3.5
  rgb_sigma: 2.0
  seed: 1

arm:
  urdf: robot/kinova_mico/urdf/m1n6s200_standalone.urdf
  base_pose: [0, 0, 0, 0, 0, 0]        # x y z (m) roll pitch yaw (deg)
  encoder_noise_deg: 0.03
  seed: 3

detector:
  enabled: true
  jitter_px: [2, 5]
  miss_rate: 0.05
  confusion_rate: 0.02
  score: [0.85, 0.07]
  min_pixels: 60
  seed: 7


objects:
  - {name: milk_carton, class: box, mesh: models/household/cc0/tetrapak/tetrapak.obj, scale: 0.0075, up: y, shape: cuboid,
     position: [0.300, 0.330], colour: [1, 1, 1], mass: 1.00}
  - {name: soup_can, class: can, mesh: models/household/ycb/YcbTomatoSoupCan/textured_simple_reoriented.obj, shape: cylinder,
     position: [0.450, 0.330], texture: textures/cc0/red_checked_tablecloth_384.jpg, mass: 0.35}
  - {name: face_cream, class: jar, mesh: models/household/cc0/cosmeticsPot/cosmeticsPot.obj, scale: 0.01, up: y, shape: cylinder,
     position: [0.600, 0.325], colour: [1, 1, 1], mass: 0.10}
  # long side along x
  - {name: cracker_box, class: box, mesh: models/household/ycb/YcbCrackerBox/textured_simple_reoriented.obj, shape: cuboid,
     position: [0.400, -0.324], yaw: 90, texture: textures/cc0/cardboard_box_512.jpg, mass: 0.41}
  - {name: chef_can, class: can, mesh: models/household/ycb/YcbMasterChefCan/textured_simple_reoriented.obj, shape: cylinder,
     position: [0.560, -0.310], colour: [0.50, 0.65, 1.0], mass: 0.41}
  # near the arm base, handle inwards
  - {name: coffee_mug, class: cup, mesh: models/household/own/mug/mug.obj, shape: cylinder,
     position: [0.230, -0.300], yaw: 60, colour: [0.30, 0.70, 0.40], mass: 0.35}
  - {name: plastic_cup, class: cup, mesh: models/household/cc0/plasticCup/plasticCup.obj, scale: 0.01, up: y, shape: cylinder,
     position: [0.450, 0.050], colour: [1, 1, 1], mass: 0.02}
  - {name: foam_brick, class: block, mesh: models/household/ycb/YcbFoamBrick/textured_simple_reoriented.obj, shape: cuboid,
     position: [0.560, -0.020], yaw: -30, colour: [1.0, 0.30, 0.25], mass: 0.03}
