-- elements not a multiple of 4 (midspan and the quarter points must be nodes)
bridge { span = 20, EI = 6e10, mass = 25000, structure = "prestressed_concrete", ballasted = true,
         line_speed = 300, deck = "fe", elements = 10 }
