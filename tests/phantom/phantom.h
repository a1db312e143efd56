#pragma once
namespace phantom {}
