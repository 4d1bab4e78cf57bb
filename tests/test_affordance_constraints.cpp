// placeholder: tests of issue 6
