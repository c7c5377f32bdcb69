# Household scene: a cluttered lunch corner, ten objects. Four cans and a mustard bottle
# stand 2-4 mm apart in a tight cluster, around them a yogurt bottle, a plastic cup, a mug,
# a jelly box, a wooden figure and a small box.
# World frame = the arm base frame (x away from the arm, z up, metres); angles in degrees.
# Format: docs/formats.md. Meshes: assets/models/household (LICENSE.md there).
desk:
  size: [0.6, 0.8]          # x (away from the arm) by y, m
  centre: [0.40, 0.0]       # centre of the top surface in the world, m
  height: 0.0               # the arm stands on the desk surface
  thickness: 0.03
  texture: textures/cc0/wood_013_color_512.jpg
  texture_tile: 0.5        # m per texture repeat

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
  - {name: chef_can, class: can, mesh: models/household/ycb/YcbMasterChefCan/textured_simple_reoriented.obj, shape: cylinder,
     position: [0.450, 0.000], colour: [0.50, 0.65, 1.0], mass: 0.41}
  # 2 mm from the chef can
  - {name: soup_can, class: can, mesh: models/household/ycb/YcbTomatoSoupCan/textured_simple_reoriented.obj, shape: cylinder,
     position: [0.450, 0.087], texture: textures/cc0/red_checked_tablecloth_384.jpg, mass: 0.35}
  # 3 mm from the chef can; rectangular: true solid a cuboid
  - {name: meat_can, class: can, mesh: models/household/ycb/YcbPottedMeatCan/textured_simple_reoriented.obj, shape: cuboid,
     position: [0.450, -0.083], yaw: 34, colour: [0.45, 0.55, 1.0], mass: 0.37}
  # 3 mm from the chef can
  - {name: mustard, class: bottle, mesh: models/household/ycb/YcbMustardBottle/textured_simple_reoriented.obj, shape: cuboid,
     position: [0.552, 0.000], yaw: 90, colour: [1.0, 0.85, 0.15], mass: 0.60}
  - {name: yogurt, class: bottle, mesh: models/household/cc0/yogurtBottle/yogurtBottle.obj, scale: 0.008, up: y, shape: cylinder,
     position: [0.360, 0.050], colour: [1, 1, 1], mass: 0.50}
  - {name: plastic_cup, class: cup, mesh: models/household/cc0/plasticCup/plasticCup.obj, scale: 0.01, up: y, shape: cylinder,
     position: [0.545, 0.115], colour: [1, 1, 1], mass: 0.02}
  - {name: jelly_box, class: box, mesh: models/household/ycb/YcbGelatinBox/textured_simple_reoriented.obj, shape: cuboid,
     position: [0.560, -0.110], colour: [1.0, 0.35, 0.40], mass: 0.10}
  - {name: coffee_mug, class: cup, mesh: models/household/own/mug/mug.obj, shape: cylinder,
     position: [0.330, -0.110], yaw: 180, texture: textures/public_domain/starry_night.jpg, mass: 0.35}
  - {name: wood_figure, class: toy, mesh: models/household/cc0/woodToy/woodToy.obj, scale: 0.01, up: y, shape: cuboid,
     position: [0.370, 0.170], yaw: -20, colour: [1, 1, 1], mass: 0.10}
  - {name: lunch_box, class: box, mesh: models/household/cc0/box/box.obj, scale: 0.0015, up: y, shape: cuboid,
     position: [0.280, 0.260], yaw: 5, colour: [1, 1, 1], mass: 0.20}
