# All boards detected in one image.
Header header                    # copied from the image (stamp and frame_id)
uint32 image_width               # [px]
uint32 image_height              # [px]
Board[] boards                   # sorted by centroid u
float64 detection_time_ms        # detection alone, without conversions [ms]
