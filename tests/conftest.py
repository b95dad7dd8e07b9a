import os

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
FMU_DIR = os.path.join(ROOT, "target", "fmu")


def fmu_path(name):
    path = os.path.join(FMU_DIR, name + ".fmu")
    if not os.path.exists(path):
        pytest.fail(f"{path} is missing: run scripts/build-fmus first (scripts/test does)")
    return path


@pytest.fixture(scope="session")
def motor_fmu():
    return fmu_path("TractionMotor")


@pytest.fixture(scope="session")
def car_fmu():
    return fmu_path("MotorCar")
