"""Package list only (everything else is in pyproject.toml).

``ctxdrive_sumo*`` is found as usual; the torch side lives in the top-level ``policy/`` folder and
installs as ``ctxdrive_policy`` (a name no other distribution uses), which pyproject's package
discovery cannot express beside a renamed folder.
"""

from setuptools import find_packages, setup

setup(packages=find_packages(include=["ctxdrive_sumo*"]) + ["ctxdrive_policy"],
      package_dir={"ctxdrive_policy": "policy"})
