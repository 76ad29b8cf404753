// Tests: text strings under charset utf8: accented letters timrom maps, a
// letter it lacks (its .notdef box), and Cyrillic, which cyrvetic keeps at
// Windows-1251 codes and so shows as boxes in UTF-8, as POV-Ray shows them.
#version 3.7;
global_settings { assumed_gamma 1 charset utf8 }
camera { location <1.5, 0.2, -3.2> look_at <1.5, 0.2, 0> }
light_source { <-3.1, 5.3, -6.7> rgb 1 }
text { ttf "timrom.ttf" "Café ü Ø" 0.3, 0 pigment { rgb 1 } translate <-0.2, 0.5, 0> }
text { ttf "cyrvetic.ttf" "Привет" 0.3, 0 pigment { rgb <1, 0.5, 0> } translate <0, -0.4, 0> }
