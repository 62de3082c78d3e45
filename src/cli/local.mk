# The georeport program: main.c parses the command line, src/cli holds the
# commands and the text views.  The model lives in libgeoreport.a.
bin_PROGRAMS += src/georeport
src_georeport_SOURCES = \
	src/main.c \
	src/cli/cli.h \
	src/cli/setup.c \
	src/cli/output.c \
	src/cli/commands.c \
	src/cli/lists.c \
	src/cli/bench.c \
	src/cli/json.h \
	src/cli/json.c \
	src/cli/print_table.c \
	src/cli/print_json.c \
	src/cli/print_spectrum.c
src_georeport_LDADD = libgeoreport.a $(LIBCONFIG_LIBS) $(GSL_LIBS) -lm
