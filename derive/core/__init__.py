"""Core: the paper's symbols and domains, the registry of declarations (the IR's front door),
the IR records the emitters read, numerical forms, and the decision procedures."""
