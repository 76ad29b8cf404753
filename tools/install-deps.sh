#!/bin/sh
# Install what snell needs to build and test on Debian/Ubuntu: the
# toolchain, autotools, libpng, OpenImageIO (library and tools), POV-Ray
# with its include files (the oracle) and its sample scenes (make
# check-corpus), cmocka for the unit tests, python3 for the test drivers,
# FreeType and GNU parallel. Run it as root, or as a user who may sudo.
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
	libfreetype-dev parallel \
	libcmocka-dev python3 valgrind >/dev/null
