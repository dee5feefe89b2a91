"""viewcalc: the Deel 1 viewing pipeline worked out exactly, checked against real OpenGL,
typeset as answer sheets and used to grade; and the Deel 2 Ferris wheel.

Course "Computer Graphics met OpenGL", KU Leuven Campus De Nayer.
"""
__version__ = "0.1.0"
