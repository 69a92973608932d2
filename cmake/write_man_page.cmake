# cmake -DEXE=sideslip -DVERSION=0.2.0 -DOUTPUT=sideslip.1 -P write_man_page.cmake
# The man page of sideslip(1), made from the CLI's own help (`sideslip help`, `sideslip help COMMAND`), so
# that the two cannot differ (tests/install/man_page_test.cpp holds it to the help).
execute_process(COMMAND ${EXE} help OUTPUT_VARIABLE top RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${EXE} help failed (${rc})")
endif()

# Troff: a backslash is \e; a line starting with '.' or '\'' would be a request: \& before it.
function(troff_text text out)
  string(REPLACE "\\" "\\e" text "${text}")
  string(REPLACE "-" "\\-" text "${text}")
  string(REGEX REPLACE "(^|\n)([.'])" "\\1\\\\&\\2" text "${text}")
  set(${out} "${text}" PARENT_SCOPE)
endfunction()

# The subcommands: the lines under "Subcommands:" of the top-level help.
string(REGEX MATCH "Subcommands:\n(.*)" listing "${top}")
set(listing "${CMAKE_MATCH_1}")
string(REGEX MATCHALL "(^|\n)  [a-z]+" words "${listing}")
set(commands "")
foreach(w ${words})
  string(STRIP "${w}" w)
  list(APPEND commands "${w}")
endforeach()
if(NOT commands)
  message(FATAL_ERROR "no subcommands in the output of ${EXE} help")
endif()

troff_text("${top}" top_text)
set(page ".TH SIDESLIP 1 \"\" \"sideslip ${VERSION}\" \"User Commands\"
.SH NAME
sideslip \\- evaluate vehicle sideslip\\-angle estimators on recorded or simulated maneuvers
.SH SYNOPSIS
.B sideslip
.I COMMAND
[\\fIOPTIONS\\fR]
.SH DESCRIPTION
The text of \\fBsideslip help\\fR and of \\fBsideslip help\\fR \\fICOMMAND\\fR for each command.
.PP
.nf
${top_text}
.fi
.SH COMMANDS
")
foreach(cmd ${commands})
  execute_process(COMMAND ${EXE} help ${cmd} OUTPUT_VARIABLE help RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${EXE} help ${cmd} failed (${rc})")
  endif()
  troff_text("${help}" help_text)
  string(APPEND page ".SS ${cmd}\n.nf\n${help_text}\n.fi\n")
endforeach()
string(APPEND page ".SH ENVIRONMENT
.TP
.B SIDESLIP_DATA_DIR
A directory holding the shipped configs/ and data/, searched for a relative input path after the
current directory (and, for a path inside a config file, after that file's directory).
.SH EXIT STATUS
0 success; 2 bad input or usage (one line on standard error); 1 internal failure.
.SH SEE ALSO
.BR sideslip\\-plot (1)
(the figures), /usr/share/doc/sideslip/README.md, /usr/share/doc/sideslip/docs/.
")
file(WRITE ${OUTPUT} "${page}")
