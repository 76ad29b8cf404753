// Tests: image_map from GIF and Targa read with their palettes: a GIF's transparent index (graphic control extension), filter and transmit per palette index and `all` on a GIF and a colour-mapped Targa, a run-length coded Targa with a 32-bit colour map (its alpha) stored top row first, one with runs, an 8-bit grey Targa, 16-bit Targa pixels (alpha from the top bit) and run-length 32-bit ones; a bump_map with use_index and a material_map from palette GIF and Targa.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <2.1037, 1.6013, -5> look_at <2.1037, 1.6013, 0> right x*4.6 up y*3.45 }
light_source { <1, 4, -10> rgb 1 }
background { rgb <0.1, 0.1, 0.15> }
plane { z, 0.5 pigment { checker rgb <0.9, 0.9, 0.2> rgb <0.2, 0.5, 0.9> scale 0.137 } finish { ambient 1 diffuse 0 } }
#declare Flat = finish { ambient 1 diffuse 0 }
#declare P = pigment { rgb <0.9, 0.85, 0.7> }
#declare A = texture { pigment { rgb <0.9, 0.3, 0.2> } finish { ambient 0.3 } }
#declare B = texture { pigment { checker rgb 1 rgb <0.2, 0.3, 0.8> scale 0.07 } finish { ambient 0.3 } }
#declare C = texture { pigment { rgb <0.2, 0.8, 0.3> } finish { ambient 0.3 } }
box { 0, <1, 1, 0.1> pigment { image_map { gif "tests/image-files/palette-alpha.gif" } } finish { Flat } translate <0, 2.2, 0> }
box { 0, <1, 1, 0.1> pigment { image_map { gif "tests/image-files/palette.gif" transmit 2, 0.6 filter 3, 0.8 } } finish { Flat } translate <1.1, 2.2, 0> }
box { 0, <1, 1, 0.1> pigment { image_map { "tests/image-files/palette.tga" filter all 0.3 transmit 5, 1 interpolate 2 } } finish { Flat } translate <2.2, 2.2, 0> }
box { 0, <1, 1, 0.1> pigment { image_map { tga "tests/image-files/palette-rle.tga" } } finish { Flat } translate <3.3, 2.2, 0> }
box { 0, <1, 1, 0.1> pigment { image_map { tga "tests/image-files/palette-runs.tga" } } finish { Flat } translate <0, 1.1, 0> }
box { 0, <1, 1, 0.1> pigment { image_map { tga "tests/image-files/grey8.tga" } } finish { Flat } translate <1.1, 1.1, 0> }
box { 0, <1, 1, 0.1> pigment { image_map { tga "tests/image-files/rgba16.tga" } } finish { Flat } translate <2.2, 1.1, 0> }
box { 0, <1, 1, 0.1> pigment { image_map { tga "tests/image-files/rgba32-rle.tga" } } finish { Flat } translate <3.3, 1.1, 0> }
box { 0, <1, 1, 0.1> pigment { P } finish { ambient 0.2 diffuse 0.8 } normal { bump_map { gif "tests/image-files/palette.gif" use_index bump_size 0.3 } } translate <0, 0, 0> }
box { 0, <1, 1, 0.1> pigment { P } finish { ambient 0.2 diffuse 0.8 } normal { bump_map { tga "tests/image-files/palette.tga" use_index bump_size 0.3 } } translate <1.1, 0, 0> }
box { 0, <1, 1, 0.1> texture { material_map { gif "tests/image-files/palette.gif" texture { A } texture { B } texture { C } } } translate <2.2, 0, 0> }
box { 0, <1, 1, 0.1> texture { material_map { tga "tests/image-files/palette-rle.tga" texture { A } texture { B } texture { C } texture { B } } } translate <3.3, 0, 0> }
