# tierlint_raw_string_literal(CONTENT_VAR OUT_VAR): sets OUT_VAR to C++ source
# text for a string literal whose value is exactly the bytes of ${CONTENT_VAR}:
# adjacent raw string literals, which the compiler joins with nothing between.
#
# - The delimiter is the first of tierlint_embed, tierlint_embed1, ... whose
#   closing sequence `)DELIMITER"` does not occur in the content, so no file can
#   end its own literal early.
# - The content is cut into pieces of at most 16000 bytes (at a line end when
#   there is one): one literal per piece keeps every piece under the smallest
#   per-literal limit of the compilers in use (MSVC's 16380 bytes); GCC and
#   Clang take long literals, and the join is byte-neutral, so the choice of
#   cuts never shows in the value.
include_guard(GLOBAL)

function(tierlint_raw_string_literal content_var out_var)
  set(content "${${content_var}}")
  set(delimiter "")
  foreach(candidate tierlint_embed tierlint_embed1 tierlint_embed2 tierlint_embed3)
    string(FIND "${content}" ")${candidate}\"" clash)
    if(clash EQUAL -1)
      set(delimiter "${candidate}")
      break()
    endif()
  endforeach()
  if(delimiter STREQUAL "")
    message(FATAL_ERROR "tierlint_raw_string_literal: every raw-string delimiter occurs in the content")
  endif()
  set(max_piece 16000)
  set(literal "")
  string(LENGTH "${content}" remaining)
  if(remaining EQUAL 0)
    set(literal "R\"${delimiter}()${delimiter}\"")
  endif()
  while(remaining GREATER 0)
    if(remaining GREATER max_piece)
      string(SUBSTRING "${content}" 0 ${max_piece} piece)
      string(FIND "${piece}" "\n" last_newline REVERSE)
      if(last_newline GREATER -1)
        math(EXPR piece_length "${last_newline} + 1")
        string(SUBSTRING "${content}" 0 ${piece_length} piece)
      else()
        set(piece_length ${max_piece})
      endif()
      string(SUBSTRING "${content}" ${piece_length} -1 content)
    else()
      set(piece "${content}")
      set(content "")
    endif()
    if(NOT literal STREQUAL "")
      string(APPEND literal "\n    ")
    endif()
    string(APPEND literal "R\"${delimiter}(${piece})${delimiter}\"")
    string(LENGTH "${content}" remaining)
  endwhile()
  set(${out_var} "${literal}" PARENT_SCOPE)
endfunction()
