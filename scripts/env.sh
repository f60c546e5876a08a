# Sourced by the scripts: MPI as root, and Debian's python with numpy/matplotlib/h5py.
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
export OMPI_MCA_rmaps_base_oversubscribe=1
PYTHON=/usr/bin/python3
