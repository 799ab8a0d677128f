from gaitlab.app import main; main()  # noqa: E702
