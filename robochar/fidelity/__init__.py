"""Personality fidelity: does a generated character have the personality it was given?

Two measurements over one grid of profiles (:mod:`.profiles`): the IPIP-NEO-120 inventory answered in character
(:mod:`.inventory`, :mod:`.answering`, :mod:`.run_inventory`) and trait recovery from observable behaviour over
everyday situations (:mod:`.behaviour`). ``benchmarks/personality_fidelity.py`` prints the headline figures;
``notebooks/06_personality_fidelity.ipynb`` makes the tables and figures. See docs/fidelity.md.
"""
