// A fine checker to the horizon: aliasing. Knobs: antialiasing threshold, depth, method.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -4> look_at <0, 1, 10> angle 60 right x*image_width/image_height }
light_source { <10, 20, -10>, rgb 1 }
background { rgb <0.3, 0.5, 0.8> }
plane { y, 0 pigment { checker rgb 1, rgb 0.05 scale 0.5 } finish { ambient 0.2 } }
