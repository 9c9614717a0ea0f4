"""(placeholder: the trajectory bindings' tests)"""


def test_placeholder():
    pass
