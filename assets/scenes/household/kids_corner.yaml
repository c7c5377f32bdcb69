# Household scene: a kids' corner on a fabric desk cover. Two wooden toy figures and a foam
# brick (irregular shapes, no class prior), an open plastic box with a gelatin box 3 mm
# beside it, a plastic cup and a soup can close to the arm.
# World frame = the arm base frame (x away from the arm, z up, metres); angles in degrees.
# Format: docs/formats.md. Meshes: assets/models/household (LICENSE.md there).
desk:
  size: [0.6, 0.8]          # x (away from the arm) by y, m
  centre: [0.40, 0.0]       # centre of the top surface in the world, m
  height: 0.0               # the arm stands on the desk surface
  thickness: 0.03
  texture: textures/cc0/fabric_plain001_700.jpg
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
  - {name: wood_figure, class: toy, mesh: models/household/cc0/woodToy/woodToy.obj, scale: 0.01, up: y, shape: cuboid,
     position: [0.420, 0.050], yaw: 30, colour: [1, 1, 1], mass: 0.10}
  - {name: foam_brick, class: block, mesh: models/household/ycb/YcbFoamBrick/textured_simple_reoriented.obj, shape: cuboid,
     position: [0.340, -0.100], yaw: 15, colour: [1.0, 0.30, 0.25], mass: 0.03}
  # open plastic box, 18 x 13 x 6 cm
  - {name: toy_box, class: box, mesh: models/household/cc0/box/box.obj, scale: 0.002, up: y, shape: cuboid,
     position: [0.560, -0.120], yaw: -10, colour: [1, 1, 1], mass: 0.20}
  # 3 mm from the toy box's +y side
  - {name: jelly_box, class: box, mesh: models/household/ycb/YcbGelatinBox/textured_simple_reoriented.obj, shape: cuboid,
     position: [0.560, -0.035], yaw: -51, colour: [1.0, 0.35, 0.40], mass: 0.10}
  - {name: wood_figure_2, class: toy, mesh: models/household/cc0/woodToy/woodToy.obj, scale: 0.01, up: y, shape: cuboid,
     position: [0.610, 0.150], yaw: 200, colour: [1, 1, 1], mass: 0.10}
  - {name: crayon_cup, class: cup, mesh: models/household/cc0/plasticCup/plasticCup.obj, scale: 0.01, up: y, shape: cylinder,
     position: [0.500, 0.230], colour: [1, 1, 1], mass: 0.02}
  # close to the arm base
  - {name: soup_can, class: can, mesh: models/household/ycb/YcbTomatoSoupCan/textured_simple_reoriented.obj, shape: cylinder,
     position: [0.240, 0.080], texture: textures/cc0/red_checked_tablecloth_384.jpg, mass: 0.35}
