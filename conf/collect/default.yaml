# task=collect (thesis §3.3.2, automated): camera poses sampled along seeded slope paths drawn by
# the slope env's own generator (env.terrain), rendered by the head camera (env.camera).
mode: auto               # auto | gui (the thesis's manual sliders; needs a display)
images: 512
images_per_path: 16      # a fresh slope path every 16 images
out_dir: data/vae_images # relative paths: repository root
x_range_m: [-0.5, 10.5]  # base x along the path (the goal is at 10 m)
lateral_m: 0.9           # |y| of the base, up to the path's edges (half width 1 m)
base_height_m: [0.40, 0.50]   # base height above the surface under it (standing: ~0.45-0.47)
yaw_deg: 25.0            # heading uniform in +-yaw_deg
pitch_jitter_deg: 4.0    # pitch = the surface slope under the base +- this
roll_jitter_deg: 4.0
lookahead_m: 1.0         # "kind ahead" in the index = terrain kind this far ahead of the eye
progress_bar: true
