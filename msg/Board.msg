# One checkerboard detected in one image.
# Corners are row-major from the corner that is top-left in the image, rows going
# down the image; pixel centres at integer coordinates (OpenCV convention).
uint32 id                        # index within the detection; boards sorted by centroid u
uint32 rows                      # inner corners along the image's v direction
uint32 cols                      # inner corners along the image's u direction
geometry_msgs/Point[] corners    # rows*cols corners: x = u [px], y = v [px], z = 0
float64[] covariances            # 3 per corner: sxx, sxy, syy [px^2]
