// Tests: a scene holding only a camera and a background colour (no objects, no lights).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -5> look_at 0 }
background { color rgb <0.2, 0.45, 0.7> }
