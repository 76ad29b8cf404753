#!/bin/sh
# Install what snell needs to build and test on Debian/Ubuntu: the
# toolchain, autotools, libpng, OpenImageIO (library and tools), POV-Ray
# with its include files (the oracle) and its sample scenes (make
# check-corpus), cmocka for the unit tests, python3 for the test drivers,
# FreeType, valgrind (the instruction-count check), GNU Parallel, munge and
# Slurm (the farm recipes' tests start a one-node cluster of their own; the
# daemons are not started here), and gnuplot for bench/accuracy's plot. The
# recipes also encode frames into a
# video where ffmpeg is installed, which is left to the user. Run it as
# root, or as a user who may sudo.
set -e
if [ "$(id -u)" -ne 0 ]; then
	exec sudo "$0" "$@"
fi
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends \
	build-essential autoconf automake pkg-config libpng-dev \
	libopenimageio-dev openimageio-tools \
	povray povray-includes povray-examples \
	libfreetype-dev parallel munge slurmctld slurmd slurm-client \
	libcmocka-dev python3 valgrind gnuplot-nox >/dev/null
