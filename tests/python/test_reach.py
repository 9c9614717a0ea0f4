"""(placeholder: the reach bindings' tests)"""


def test_placeholder():
    pass
