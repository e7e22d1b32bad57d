 image_w: 479
caM-L:,
  _width: 640
image_height: 479
cam.5,
    0, 501, 240, 0,%YAM-L:1.0-
- r1.0-
- ra"
camera_matrix  0, 501, 240, 0,%YAM-L:1.0-
- r&"
camera_matrix:
  rows: 3
 ows: 2
  colage_heig,t: 480co