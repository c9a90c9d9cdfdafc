#pragma once
// contacts.csv: the contact list with its history, for restarts. Columns
//   i,k,wall,gT,gN,nx,ny,li,lk,fN,fT,slipping
// (wall, slipping: 0/1; lengths [m], forces [N]; %.17g). A restart reads discs.csv into a
// fresh World, then
//     world.contacts = dda::readContactsCsv(dir + "/contacts.csv", world);
//     world.contactsCurrent = true;     // forces of the file are those of the saved state
// and continues exactly as the uninterrupted run would.

#include "dda/Contact.hpp"

#include <string>

namespace dda {

class World;

void writeContactsCsv(const std::string& path, const ContactList& contacts);

//! Reads and checks (indices against world, sorted unique keys); throws dda::CsvError.
ContactList readContactsCsv(const std::string& path, const World& world);

//! Both: readContactsCsv into world.contacts and sets world.contactsCurrent.
void restoreContacts(const std::string& path, World& world);

} // namespace dda
