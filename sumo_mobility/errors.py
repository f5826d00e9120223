"""The one base class of the errors sumo_mobility raises on purpose.

Every error a user can cause (a bad file, key or value, a SUMO that refuses a scenario, a
folder that can't be written) is a :class:`SumoMobilityError`, and its message names the file,
the key or line, the value and the fix.  The CLI prints those as one line; anything else is a
bug of ours and prints its traceback.  Each layer defines its own subclasses
(``ModelError``, ``NetworkError``, ``ScenarioError``, ``SimulationError``, ``BatchError``,
``StudyError``), which keep their historical built-in bases (``ValueError``,
``RuntimeError``) so that code catching those still works.
"""

from __future__ import annotations


class SumoMobilityError(Exception):
    """An error of the user's input or environment, with a message that says how to fix it."""
