"""Physical constants shared by every model (SI units).

One constant per line, each with its unit. The paper uses g = 9.81 m/s^2 throughout.
"""

G = 9.81  # gravitational acceleration [m/s^2], as in the paper
RHO_AIR = 1.2  # density of air at sea level and 20 C [kg/m^3]
SHEAR_FACTOR = 5.0 / 6.0  # Mindlin transverse-shear correction factor [-]

#: the two variants of the coupled model: "paper" (the equations as printed) and
#: "consistent" (see decel.model.equations); a vocabulary shared by the model and its
#: SymPy derivation
VARIANTS = ("paper", "consistent")
