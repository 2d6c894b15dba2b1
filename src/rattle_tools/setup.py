# Installs the rattle_tools Python package (catkin_python_setup); not for pip.
from setuptools import setup

from catkin_pkg.python_setup import generate_distutils_setup

setup(**generate_distutils_setup(packages=["rattle_tools"], package_dir={"": "src"}))
