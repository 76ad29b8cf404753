// Tests: a scene that starts with a byte order mark has its text strings
// read as UTF-8 (POV-Ray switches on the leading byte), so the accented
// letters are drawn instead of replaced by spaces.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <1.5,0.3,-3> look_at <1.5,0.3,0> }
light_source { <-3,5,-6> rgb 1 }
text { ttf "timrom.ttf" "Café Ø" 0.3, 0 pigment { rgb 1 } }
