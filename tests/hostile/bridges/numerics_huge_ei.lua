-- EI 1e300: frequencies beyond any bridge
bridge { span = 20, EI = 1e300, mass = 15000, structure = "prestressed_concrete", ballasted = true, line_speed = 300 }
