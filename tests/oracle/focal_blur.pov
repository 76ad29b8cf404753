// Tests: focal blur (aperture, blur_samples, focal_point) with every one of 150 lens samples traced (variance 0): the middle sphere in focus, the rest blurred. Bar 40 dB, 5% of pixels: both renderers are Monte-Carlo with their own lens patterns, so about 3% of pixels differ by their noise.
// snell-test: --psnr 40 --max-off 5
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.3, 1.7, -6.2> look_at <0, 0.9, 0> right x*4/3 aperture 0.6 blur_samples 150 variance 0 focal_point <0, 1, 0> }
light_source { <-5, 9, -6> rgb 1 }
background { rgb <0.2, 0.3, 0.7> }
plane { y, -0.013 pigment { checker rgb 0.9 rgb 0.2 scale 1.37 translate <0.31, 0, 0.17> } }
sphere { <0, 1, 0>, 1 pigment { rgb <0.9, 0.3, 0.2> } }
sphere { <-1.8, 0.6, -2.9>, 0.6 pigment { rgb <0.2, 0.8, 0.3> } }
sphere { <2.7, 1.3, 4.1>, 1.3 pigment { rgb <0.3, 0.4, 0.9> } }
