"""nbgrader's configuration for the geolab course (read by every `nbgrader ...` command run here).

The repository is the course directory, in nbgrader's standard layout with two of its folders
renamed: `solutions/<assignment>/` is nbgrader's `source/` (the one copy that is edited) and
`exercises/<assignment>/` is its `release/` (the student copies, generated, never edited).
Each lesson folder (`lesson01`, `lesson02`, ...) is one nbgrader assignment. The folders of the
grading round (`submitted/`, `autograded/`, `feedback/`) and `gradebook.db` keep nbgrader's
names and appear beside them only on the machine that grades.

`python -m geolab.grading.exercises generate` runs nbgrader's own generate step with this file, so the
student copies in the repository and those released on JupyterHub are the same files.
"""

import os

c = get_config()  # noqa: F821 (provided by traitlets when nbgrader loads this file)

c.CourseDirectory.root = os.path.dirname(os.path.abspath(__file__))
c.CourseDirectory.course_id = "geolab"
c.CourseDirectory.source_directory = "solutions"
c.CourseDirectory.release_directory = "exercises"
# The authoring guide, caches and the hints of the exercises (`NN_name.hints.toml`, feedback
# for the grader that students must not see) in solutions/ are not part of any assignment.
c.CourseDirectory.ignore = [
    ".ipynb_checkpoints",
    "*.pyc",
    "__pycache__",
    "feedback",
    "README.md",
    "*.hints.toml",
]

# What the student sees where code is missing (nbgrader's default, spelled out).
c.ClearSolutions.code_stub = {"python": "# YOUR CODE HERE\nraise NotImplementedError()"}
c.ClearSolutions.text_stub = "YOUR ANSWER HERE"
# Outputs go, and so does per-cell execution metadata (timestamps), so that generating twice
# gives the same bytes.
c.ClearOutput.remove_metadata_fields = ["collapsed", "scrolled", "execution", "ExecuteTime"]

# Grading on JupyterHub (nbgrader autograde): a cell may run this long before it is
# interrupted, and the kernel is then restarted for the next notebook.
c.ExecutePreprocessor.timeout = 60
c.Execute.interrupt_on_timeout = True
