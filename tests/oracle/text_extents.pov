// Tests: min_extent and max_extent of text (POV-Ray's usual way to centre a
// title), of a sphere and of a scaled box: the word is centred on the origin
// and a thin frame is drawn from its extents, so both show in the picture.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.3, 0.9, -3.6> look_at <0, 0.1, 0> angle 50 }
light_source { <-5.3, 8.1, -9.7> rgb 1 }
plane { y, -0.71 pigment { checker rgb 0.85 rgb 0.4 scale 0.5 } }
#declare Word = text { ttf "timrom.ttf" "Centred" 0.3, 0 }
#declare Lo = min_extent(Word);
#declare Hi = max_extent(Word);
object { Word translate -(Lo + Hi) / 2 pigment { rgb <1, 0.55, 0.2> } }
box { Lo - 0.02, <Hi.x + 0.02, Lo.y, Hi.z> translate -(Lo + Hi) / 2 pigment { rgb <0.3, 0.6, 1> } }
#declare Ball = sphere { <0.3, 0.2, 0.1>, 0.25 scale <1, 2, 1> }
sphere { (min_extent(Ball) + max_extent(Ball)) / 2 - <1.2, 0.9, 0>, vlength(max_extent(Ball) - min_extent(Ball)) / 8
	pigment { rgb <0.4, 0.95, 0.45> } }
#declare Slab = box { -1, 1 scale <0.2, 0.1, 0.3> translate <1, 0, 0> }
box { min_extent(Slab), max_extent(Slab) translate <0, -0.5, 0> pigment { rgb 0.9 } }
