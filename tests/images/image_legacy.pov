// Tests: image files in a legacy scene (no #version, no assumed_gamma): values used as stored whatever the file says, except where a gamma keyword decodes them.
camera { orthographic location <2.1037, 1.0513, -5> look_at <2.1037, 1.0513, 0> right x*4.6 up y*3.45 }
light_source { <1, 4, -10> rgb 1 }
background { rgb <0.1, 0.1, 0.15> }
#declare Flat = finish { ambient 1 diffuse 0 }
box { 0, <1, 1, 0.1> pigment { image_map { png "tests/image-files/rgb8.png" } } finish { Flat } translate <0, 1.1, 0> }
box { 0, <1, 1, 0.1> pigment { image_map { png "tests/image-files/rgb8-linear.png" } } finish { Flat } translate <1.1, 1.1, 0> }
box { 0, <1, 1, 0.1> pigment { image_map { ppm "tests/image-files/rgb8.ppm" } } finish { Flat } translate <2.2, 1.1, 0> }
box { 0, <1, 1, 0.1> pigment { image_map { png "tests/image-files/palette.png" } } finish { Flat } translate <3.3, 1.1, 0> }
box { 0, <1, 1, 0.1> pigment { image_map { png "tests/image-files/rgb8.png" gamma 2.2 } } finish { Flat } translate <0, 0, 0> }
box { 0, <1, 1, 0.1> pigment { image_map { jpeg "tests/image-files/rgb8.jpg" } } finish { Flat } translate <1.1, 0, 0> }
box { 0, <1, 1, 0.1> pigment { image_map { png "tests/image-files/grey16.png" } } finish { Flat } translate <2.2, 0, 0> }
box { 0, <1, 1, 0.1> pigment { image_map { exr "tests/image-files/rgb.exr" } } finish { Flat } translate <3.3, 0, 0> }
