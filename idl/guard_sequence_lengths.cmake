# cmake -DGBC_GENERATED_SOURCES="a.cxx|b.cxx|..." -P guard_sequence_lengths.cmake
#
# Patches fastddsgen 2.3's generated deserialize() for sequences of bounded strings (e.g.
# ServiceStatus' sequence<RequestId>): it reads the element count and calls resize(count) before
# reading any element, without the check Fast CDR makes for every other sequence (count <= bytes
# left). A 30-byte sample declaring 4e9 ids made every reader allocate and zero up to 4e9 x 72 bytes
# (tests/fuzz/regressions/idl_service_status). Every element takes at least 4 bytes on the wire
# (its length), so the patch first jumps 4 x count bytes ahead and back, and throws Fast CDR's
# NotEnoughMemoryException when they are not there (Cdr::jump returns false), which the generated
# deserialize() turns into `false`.
# Fails the build when a resize(sequence_size) is left unpatched (a fastddsgen that writes it
# differently).
string(REPLACE "|" ";" sources "${GBC_GENERATED_SOURCES}")
set(guard "{ eprosima::fastcdr::Cdr::state gbc_before(dcdr); if (!dcdr.jump(4u * static_cast<size_t>(sequence_size))) throw eprosima::fastcdr::exception::NotEnoughMemoryException(eprosima::fastcdr::exception::NotEnoughMemoryException::NOT_ENOUGH_MEMORY_MESSAGE_DEFAULT); dcdr.setState(gbc_before); }  // gbc: idl/guard_sequence_lengths.cmake")
foreach(source IN LISTS sources)
  file(READ "${source}" text)
  string(REGEX REPLACE "(dcdr >> sequence_size;\n)( *)(m_[A-Za-z0-9_]+\\.resize\\(sequence_size\\);)"
         "\\1\\2${guard}\n\\2\\3" patched "${text}")
  string(REGEX MATCHALL "resize\\(sequence_size\\)" resizes "${patched}")
  string(REGEX MATCHALL "gbc: idl/guard_sequence_lengths.cmake" guards "${patched}")
  list(LENGTH resizes n_resizes)
  list(LENGTH guards n_guards)
  if(NOT n_resizes EQUAL n_guards)
    message(FATAL_ERROR "guard_sequence_lengths: ${source} has ${n_resizes} resize(sequence_size) but ${n_guards} guards; "
                        "fastddsgen's output changed, update idl/guard_sequence_lengths.cmake")
  endif()
  if(NOT patched STREQUAL text)
    file(WRITE "${source}" "${patched}")
  endif()
endforeach()
