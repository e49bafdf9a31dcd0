-- in range one by one, but n_0 = 17 kHz together
bridge { span = 3, EI = 1e13, mass = 1000, structure = "prestressed_concrete", ballasted = true, line_speed = 300 }
