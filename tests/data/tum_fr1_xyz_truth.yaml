# True objects of ../shared/data/rgbd/tum_fr1_xyz_37f (TUM RGB-D freiburg1_xyz, 37 frames),
# in the frame of its groundtruth.txt (the motion-capture frame, z up; metres), for
# `activemap map --tum ... --truth tests/data/tum_fr1_xyz_truth.yaml` (docs/formats.md).
#
# A CALIBRATION SET: measured on the same frames the map is made from, not by hand on the
# real desk. Measured independently of the mapper (tests/app/map/desk_depth_boxes.hpp,
# checked by tests/app/map/test_truth_file.cpp, which prints these numbers again): every
# 2nd depth pixel of all 37 frames, distortion removed, back-projected with the
# ground-truth pose at the depth image's time; the table plane fitted to that cloud
# (RANSAC, 1 cm; n = (0.017, -0.027, 0.9995), 1.8 deg off level, at z ~ 0.77 m); each
# object measured inside a window drawn around it on the cloud's height map (the windows
# are in the test). Sizes carry the depth's blur at the edges (about 1 cm on each side
# at 1 m): the keyboard measures 19 x 47 cm where such keyboards are about 17-19 x 45-46.
# Objects the excerpt shows but that are left out: the monitors (their tops and backs
# are out of view), the "Multiple View Geometry" book (too flat and against the
# telephone to box apart), the telephone, the flour bag, the pen glass (pens stick out
# of it), the mouse and the cables.
frame: groundtruth.txt of tum_fr1_xyz_37f
objects:
  - name: keyboard
    class: keyboard
    shape: cuboid
    centre: [0.708, 0.948, 0.794]
    yaw_deg: 10.6
    size: [0.194, 0.471, 0.042]
    note: >-
      the minimum-area box of the 1 cm cells of 40 or more points 1.8 cm or more above the
      table in the window x 0.50-0.95, y 0.65-1.30; top = the 0.98 quantile of its heights
  - name: book_blue
    class: book
    shape: cuboid
    centre: [0.065, 0.102, 0.800]
    yaw_deg: 80.5
    size: [0.234, 0.285, 0.077]
    note: >-
      the dark blue book at the desk's left (image 0: around pixel 100, 225; 7.7 cm: the
      book and what lies under its near edge), measured as the keyboard, window
      x -0.10-0.23, y -0.06-0.26
  - name: book_purple
    class: book
    shape: cuboid
    centre: [-0.151, -0.066, 0.784]
    yaw_deg: 53.1
    size: [0.206, 0.238, 0.046]
    note: >-
      the purple book behind it, a toy on it (image 0: around pixel 65, 195), measured as
      the keyboard, window x -0.32-0.01, y -0.24-0.10
  - name: paper_cup
    class: cup
    shape: cylinder
    centre: [0.543, 0.691, 0.823]
    size: [0.079, 0.107]
    note: >-
      the white paper cup beside the monitor's foot: the circle fitted to the points 7-11.5
      cm above the table in the window x 0.50-0.60, y 0.64-0.74 (its wall and rim), the
      height the 0.98 quantile of the points inside it
