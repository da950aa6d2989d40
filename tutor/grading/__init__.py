"""Grading students' programs: ``tutor exercise check NAME PROGRAM.c... | FOLDER [--csv FILE]``.

A program is read through import-c (a saved scene as it is) and graded like a saved scene: against an
exercise's target picture (tutor.lessons), or against a rubric (:mod:`.rubric`, data in
``presets/rubrics/``): criteria of a few kinds (:mod:`.criteria`) measured on the scene's world-space
geometry (:mod:`.placement`) and its rendered first frame.  :mod:`.programs` reads the programs and
writes the lines and the CSV.
"""
