# The periskin executable (GUI, CLI sub-commands, headless runner) is added here.
