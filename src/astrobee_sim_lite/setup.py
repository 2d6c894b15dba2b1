# Installs the astrobee_sim_lite Python package (catkin_python_setup): the sys_monitor stand-in's core.
from setuptools import setup

from catkin_pkg.python_setup import generate_distutils_setup

setup(**generate_distutils_setup(packages=["astrobee_sim_lite"], package_dir={"": "src"}))
