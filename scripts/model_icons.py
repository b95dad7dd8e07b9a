"""Draws the two FMUs' icons (model.png at the archive root, shown by FMI tools):
modelDescription/TractionMotor.png and modelDescription/MotorCar.png, 256 x 256 px.

    .venv/bin/python scripts/model_icons.py      (scripts/venv makes the venv)
"""

import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import Circle, FancyBboxPatch, Rectangle  # noqa: E402

OUT = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "modelDescription")
BLUE, GREY, DARK = "#1f5fa8", "#d9dde3", "#222222"


def canvas():
    fig = plt.figure(figsize=(2.56, 2.56), dpi=100)
    ax = fig.add_axes([0, 0, 1, 1])
    ax.set_xlim(0, 100)
    ax.set_ylim(0, 100)
    ax.set_aspect("equal")
    ax.axis("off")
    return fig, ax


def traction_motor():
    fig, ax = canvas()
    # DC link and two-level inverter with its DTC.
    ax.add_patch(FancyBboxPatch((6, 30), 30, 40, boxstyle="round,pad=1", fc=GREY, ec=DARK, lw=1.5))
    ax.text(21, 58, "DTC", ha="center", va="center", fontsize=13, weight="bold", color=BLUE)
    ax.text(21, 42, "VSI", ha="center", va="center", fontsize=11, color=DARK)
    ax.plot([2, 6], [62, 62], color=DARK, lw=1.5)
    ax.plot([2, 6], [38, 38], color=DARK, lw=1.5)
    ax.text(3, 50, "Vdc", ha="center", va="center", fontsize=7, rotation=90)
    # Three phases to the machine.
    for y in (42, 50, 58):
        ax.plot([37, 52], [y, y], color=DARK, lw=1.5)
    ax.add_patch(Circle((66, 50), 15, fc="white", ec=BLUE, lw=3))
    ax.text(66, 53, "M", ha="center", va="center", fontsize=16, weight="bold", color=BLUE)
    ax.text(66, 43, "3~", ha="center", va="center", fontsize=9, color=BLUE)
    # Shaft: torque out, speed in.
    ax.add_patch(Rectangle((81, 48), 15, 4, fc=DARK))
    ax.annotate("", xy=(97, 70), xytext=(82, 70), arrowprops=dict(arrowstyle="->", lw=1.5))
    ax.text(89, 75, "T_e", ha="center", fontsize=8)
    ax.annotate("", xy=(82, 30), xytext=(97, 30), arrowprops=dict(arrowstyle="->", lw=1.5))
    ax.text(89, 22, "ω_m", ha="center", fontsize=8)
    ax.text(50, 8, "TractionMotor", ha="center", fontsize=11, weight="bold", color=DARK)
    fig.savefig(os.path.join(OUT, "TractionMotor.png"))
    plt.close(fig)


def motor_car():
    fig, ax = canvas()
    # Car body on two air springs per bogie.
    ax.add_patch(FancyBboxPatch((6, 52), 88, 26, boxstyle="round,pad=1.5", fc=GREY, ec=DARK, lw=1.5))
    for x in range(13, 84, 12):
        ax.add_patch(Rectangle((x, 66), 7, 6, fc="white", ec=DARK, lw=0.8))
    for xb in (25, 75):
        ax.add_patch(Rectangle((xb - 6, 46), 12, 5, fc=BLUE, ec=DARK, lw=0.8))
        # Bogie frame, two wheelsets, each with its motor and gearbox.
        ax.add_patch(Rectangle((xb - 18, 36), 36, 8, fc="white", ec=DARK, lw=1.5))
        for xw in (xb - 10, xb + 10):
            ax.add_patch(Circle((xw, 30), 8, fc="white", ec=DARK, lw=2))
            ax.add_patch(Circle((xw, 30), 2.5, fc=BLUE, ec=BLUE))
    ax.plot([0, 100], [21.5, 21.5], color=DARK, lw=2.5)
    ax.text(50, 8, "MotorCar", ha="center", fontsize=11, weight="bold", color=DARK)
    ax.text(50, 88, "66 DOF", ha="center", fontsize=9, color=BLUE)
    fig.savefig(os.path.join(OUT, "MotorCar.png"))
    plt.close(fig)


if __name__ == "__main__":
    traction_motor()
    motor_car()
