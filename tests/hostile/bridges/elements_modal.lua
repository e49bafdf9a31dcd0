-- elements given for the modal deck
bridge { span = 20, EI = 6e10, mass = 25000, structure = "prestressed_concrete", ballasted = true,
         line_speed = 300, elements = 8 }
