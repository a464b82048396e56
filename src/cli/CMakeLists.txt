# tptdg-figure: a thin main() over run(argc, argv), one file per subcommand.
