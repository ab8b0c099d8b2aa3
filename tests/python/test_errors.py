"""agrimot's exception classes: one base for all, each also the built-in a numpy user expects."""

import agrimot


def test_every_error_derives_from_agrimot_error():
    for cls in (agrimot.InvalidArgument, agrimot.ParseError, agrimot.NumericalError):
        assert issubclass(cls, agrimot.Error)
    assert issubclass(agrimot.Error, Exception)


def test_each_error_is_also_the_builtin_for_its_fault():
    assert issubclass(agrimot.InvalidArgument, ValueError)
    assert issubclass(agrimot.ParseError, ValueError)
    assert issubclass(agrimot.NumericalError, ArithmeticError)
    assert not issubclass(agrimot.NumericalError, ValueError)


def test_the_classes_live_in_the_agrimot_namespace():
    assert agrimot.InvalidArgument.__module__ == "agrimot"
    assert agrimot.InvalidArgument.__name__ == "InvalidArgument"
