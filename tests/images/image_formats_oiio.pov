// Tests: image_map from JPEG, GIF, OpenEXR and Radiance HDR (through OpenImageIO), named and guessed from the extension.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <2.1037, 1.0513, -5> look_at <2.1037, 1.0513, 0> right x*4.6 up y*3.45 }
light_source { <1, 4, -10> rgb 1 }
background { rgb <0.1, 0.1, 0.15> }
#declare Flat = finish { ambient 1 diffuse 0 }
box { 0, <1, 1, 0.1> pigment { image_map { jpeg "tests/image-files/rgb8.jpg" } } finish { Flat } translate <0, 1.1, 0> }
box { 0, <1, 1, 0.1> pigment { image_map { "tests/image-files/rgb8.jpg" } } finish { Flat } translate <1.1, 1.1, 0> }
box { 0, <1, 1, 0.1> pigment { image_map { gif "tests/image-files/rgb8.gif" } } finish { Flat } translate <2.2, 1.1, 0> }
box { 0, <1, 1, 0.1> pigment { image_map { exr "tests/image-files/rgb.exr" } } finish { Flat } translate <3.3, 1.1, 0> }
box { 0, <1, 1, 0.1> pigment { image_map { hdr "tests/image-files/rgb.hdr" } } finish { Flat } translate <0, 0, 0> }
box { 0, <1, 1, 0.1> pigment { image_map { "tests/image-files/rgb.exr" } } finish { Flat } translate <1.1, 0, 0> }
box { 0, <1, 1, 0.1> pigment { image_map { "tests/image-files/rgb.hdr" } } finish { Flat } translate <2.2, 0, 0> }
box { 0, <1, 1, 0.1> pigment { image_map { png "tests/image-files/rgb8.png" once } } finish { Flat } translate <3.3, 0, 0> }
