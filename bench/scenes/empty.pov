// The start-up scene: a camera and a background, nothing to parse or trace.
// bench/run.sh renders it at 1x1 to time what a renderer costs before any
// real work (process start, option and scene parsing, image output).
#version 3.7;
camera { location <0, 0, -1> look_at 0 }
background { rgb <0.2, 0.3, 0.4> }
