"""The small linear-gear drop spec that the command-line and spec tests both start from."""

#: a linear strut on a linear tyre, every value with a unit; tests change it by ``str.replace``
LINEAR = """
[drop]
name = "toy gear"
mass_sprung = "800 kg"
mass_unsprung = "80 kg"
sink_speed = "2 m/s"
duration = "0.3 s"
[strut]
type = "linear"
stroke_max = "400 mm"
stiffness = "100 N/mm"
damping = "2500 N s/m"
[tyre]
stiffness = "1000 N/mm"
"""
